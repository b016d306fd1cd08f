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

#include "vtkFileWriter.H"

class vtkPolyData;

namespace Foam
{
namespace dem
{

/*---------------------------------------------------------------------------*\
                      Class particleVtkWriter Declaration
\*---------------------------------------------------------------------------*/

class particleVtkWriter
:
    public vtkFileWriter
{
public:

    //- Construct for a directory and base name; keeps the entries of an
    //  existing series file up to startTime (restarts). Pieces (particles
    //  split between processes): the series lists .pvtp summaries
    //  (<name>.pvtp.series)
    particleVtkWriter
    (
        const std::string& dir,
        const std::string& name,
        const double startTime,
        const bool pieces = false
    )
    :
        vtkFileWriter(dir, name, pieces ? "pvtp" : "vtp", startTime)
    {}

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

    //- Write one time of particles split between processes: this
    //  process's n particles as piece <name>_<time>/<name>_<rank>.vtp,
    //  and, on rank 0, the summary <name>_<time>.pvtp of the nRanks
    //  pieces that ParaView opens as one, entered in the series; returns
    //  the piece written (empty on failure)
    std::string writePiece
    (
        const std::string& timeName,
        const double time,
        const long n,
        const double* points,
        const std::vector<field>& fields,
        const int rank,
        const int nRanks
    );


private:

    //- The poly data of n points (x y z interleaved) with point fields
    static vtkPolyData* polyData
    (
        const long n,
        const double* points,
        const std::vector<field>& fields
    );
};


} // End namespace dem
} // End namespace Foam

#endif

// ************************************************************************* //
