/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::vtkFileWriter

Description
    What the modules' VTK writers share: the output directory and base
    name, the ParaView time series (vtkSeriesFile), the named fields, and
    (in vtkFileWriterTemplates.H, for the writers' own sources only) the
    copy of the fields into VTK arrays, the TimeValue field and the XML
    file written in appended raw mode. Standard C++ only: the VTK headers
    stay out of translation units that include OpenFOAM.

SourceFiles
    vtkFileWriterTemplates.H

\*---------------------------------------------------------------------------*/

#ifndef vtkFileWriter_H
#define vtkFileWriter_H

#include "vtkSeriesFile.H"
#include <string>
#include <vector>

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class vtkFileWriter Declaration
\*---------------------------------------------------------------------------*/

class vtkFileWriter
{
public:

    //- A named field: 1 (scalar) or 3 (vector) components per point or cell
    struct field
    {
        std::string name;
        int nComponents;
        const double* data;
    };


protected:

    //- Directory and base name of the files
    std::string dir_;
    std::string name_;

    //- File extension (vtp, vti)
    std::string ext_;

    //- The ParaView series file
    vtkSeriesFile series_;


    //- Construct for a directory, base name and extension; keeps the
    //  entries of an existing series file up to startTime (restarts)
    vtkFileWriter
    (
        const std::string& dir,
        const std::string& name,
        const std::string& ext,
        const double startTime
    )
    :
        dir_(dir),
        name_(name),
        ext_(ext),
        series_(dir + "/" + name + "." + ext + ".series", startTime)
    {}


    //- Add the fields as arrays of n tuples to VTK point or cell data
    template<class Attributes>
    static void addFields
    (
        Attributes* data,
        const std::vector<field>& fields,
        const long n
    );

    //- Add the time as field data TimeValue (read by ParaView)
    template<class DataSet>
    static void addTimeValue(DataSet* data, const double time);

    //- Write a data set to path with an XML writer of type Writer
    //  (appended raw data); false on failure
    template<class Writer, class DataSet>
    static bool writeXml(DataSet* data, const std::string& path);

    //- Write the data set of one time with an XML writer of type Writer
    //  (TimeValue added, appended raw data), enter it in the series;
    //  returns the path written, empty on failure
    template<class Writer, class DataSet>
    std::string writeTime
    (
        DataSet* data,
        const std::string& timeName,
        const double time
    );


    //- The declarations of the fields' arrays in a parallel summary
    //  (.pvti, .pvtp: the layout of VTK's parallel XML formats)
    static std::string summaryArrays(const std::vector<field>& fields);

    //- Write a parallel summary file of the given text into the directory
    //  (through a temporary and a rename: a reader never sees half of
    //  it) and enter it in the series; false on failure
    bool writeSummary
    (
        const std::string& summary,
        const std::string& text,
        const double time
    );


public:

    const std::string& seriesFile() const { return series_.file(); }
};


} // End namespace Foam

#endif

// ************************************************************************* //
