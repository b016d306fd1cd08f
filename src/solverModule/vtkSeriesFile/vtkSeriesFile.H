/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::vtkSeriesFile

Description
    A ParaView time-series file (<name>.<ext>.series): the list of the VTK
    files written with their times. On construction it keeps the entries of
    an existing file up to the start time (a restart continues the series),
    and it is rewritten atomically (temporary file and rename) after each
    addition. Standard C++ only (no VTK, no OpenFOAM header), so that any
    writer can use it.

SourceFiles
    vtkSeriesFile.C

\*---------------------------------------------------------------------------*/

#ifndef vtkSeriesFile_H
#define vtkSeriesFile_H

#include <string>
#include <vector>
#include <utility>

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class vtkSeriesFile Declaration
\*---------------------------------------------------------------------------*/

class vtkSeriesFile
{
    //- The series file
    std::string file_;

    //- Entries (file name, time)
    std::vector<std::pair<std::string, double>> entries_;


public:

    //- Read file, keeping its entries up to startTime
    vtkSeriesFile(const std::string& file, const double startTime);

    //- Add (or replace) the entry of a file and rewrite the series
    bool add(const std::string& name, const double time);

    const std::string& file() const { return file_; }
};


} // End namespace Foam

#endif

// ************************************************************************* //
