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
#include <array>

class vtkImageData;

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
    //- A new image of a block of n cells of size dx at cell offset o,
    //  the fields as cell data (the caller takes the reference)
    static vtkImageData* image
    (
        const int n[3],
        const int o[3],
        const double dx,
        const std::vector<field>& fields
    );


public:

    //- Construct for a directory and base name; reads an existing series
    //  file and keeps its entries before startTime (restarts). A parallel
    //  run's series lists .pvti summaries (<name>.pvti.series)
    latticeVtkWriter
    (
        const std::string& dir,
        const std::string& name,
        const double startTime,
        const bool parallel = false
    )
    :
        vtkFileWriter(dir, name, parallel ? "pvti" : "vti", startTime)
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

    //- Write one time of a parallel run: this process's block of n cells
    //  at cell offset o as piece <name>_<time>/<name>_<rank>.vti, and, on
    //  rank 0, the summary <name>_<time>.pvti of the pieces of all
    //  blocks (offsets and sizes listed by rank) that ParaView opens as
    //  one image, entered in the series; returns the piece written
    std::string writePiece
    (
        const std::string& timeName,
        const double time,
        const int n[3],
        const int o[3],
        const double dx,
        const std::vector<field>& fields,
        const int rank,
        const std::vector<std::array<int, 6>>& blocks
    );
};


} // End namespace lbm
} // End namespace Foam

#endif

// ************************************************************************* //
