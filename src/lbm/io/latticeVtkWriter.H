/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::lbm::latticeVtkWriter

Description
    Writes lattice fields as VTK XML image data (.vti) through the VTK
    library, one file per write time, and keeps a ParaView time-series
    file (<name>.vti.series) listing them with their times. Cells of the
    image are the lattice cells, so fields are cell data.

    This header and its source use no OpenFOAM header: VTK and OpenFOAM
    macros stay in separate translation units.

SourceFiles
    latticeVtkWriter.C

\*---------------------------------------------------------------------------*/

#ifndef latticeVtkWriter_H
#define latticeVtkWriter_H

#include "vtkFileWriter.H"

namespace Foam
{
namespace lbm
{

/*---------------------------------------------------------------------------*\
                       Class latticeVtkWriter Declaration
\*---------------------------------------------------------------------------*/

class latticeVtkWriter
:
    public vtkFileWriter
{
public:

    //- Construct for a directory and base name; reads an existing series
    //  file and keeps its entries before startTime (restarts)
    latticeVtkWriter
    (
        const std::string& dir,
        const std::string& name,
        const double startTime
    )
    :
        vtkFileWriter(dir, name, "vti", startTime)
    {}

    //- Write one time: the image of n[0] x n[1] x n[2] cells of size dx
    //  with the origin at the lower corner, fields as cell data; returns
    //  the file written (empty on failure)
    std::string write
    (
        const std::string& timeName,
        const double time,
        const int n[3],
        const double dx,
        const std::vector<field>& fields
    );
};


} // End namespace lbm
} // End namespace Foam

#endif

// ************************************************************************* //
