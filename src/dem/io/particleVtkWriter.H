/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::dem::particleVtkWriter

Description
    Writes the particles as VTK XML poly data (.vtp: one vertex per
    particle, with point data such as diameter, velocity, angular velocity
    and force) through the VTK library, one file per write time, and keeps a
    ParaView time-series file (<name>.vtp.series). In ParaView, show the
    points with the "Point Gaussian" representation scaled by "diameter"
    (or apply a Glyph filter with sphere glyphs scaled by diameter).

    This header and its source use no OpenFOAM header: VTK and OpenFOAM
    macros stay in separate translation units.

SourceFiles
    particleVtkWriter.C

\*---------------------------------------------------------------------------*/

#ifndef particleVtkWriter_H
#define particleVtkWriter_H

#include "vtkSeriesFile.H"
#include <string>
#include <vector>

namespace Foam
{
namespace dem
{

/*---------------------------------------------------------------------------*\
                      Class particleVtkWriter Declaration
\*---------------------------------------------------------------------------*/

class particleVtkWriter
{
public:

    //- A named point field: 1 (scalar) or 3 (vector) components per point
    struct field
    {
        std::string name;
        int nComponents;
        const double* data;
    };


private:

    std::string dir_;
    std::string name_;

    //- The time series of the files written
    vtkSeriesFile series_;


public:

    //- Construct for a directory and base name; keeps the entries of an
    //  existing series file up to startTime (restarts)
    particleVtkWriter
    (
        const std::string& dir,
        const std::string& name,
        const double startTime
    );

    //- Write one time: n points (x y z interleaved) with point fields;
    //  returns the file written (empty on failure)
    std::string write
    (
        const std::string& timeName,
        const double time,
        const long n,
        const double* points,
        const std::vector<field>& fields
    );

    const std::string& seriesFile() const { return series_.file(); }
};


} // End namespace dem
} // End namespace Foam

#endif

// ************************************************************************* //
