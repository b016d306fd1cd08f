/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The VTK side of vtkFileWriter: include only from a writer's source,
    which uses no OpenFOAM header.

\*---------------------------------------------------------------------------*/

#ifndef vtkFileWriterTemplates_H
#define vtkFileWriterTemplates_H

#include "vtkFileWriter.H"

#include <vtkSmartPointer.h>
#include <vtkDoubleArray.h>
#include <vtkFieldData.h>

#include <sys/stat.h>
#include <fstream>
#include <cstdio>

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Attributes>
void Foam::vtkFileWriter::addFields
(
    Attributes* data,
    const std::vector<field>& fields,
    const long n
)
{
    for (const field& fld : fields)
    {
        auto arr = vtkSmartPointer<vtkDoubleArray>::New();
        arr->SetName(fld.name.c_str());
        arr->SetNumberOfComponents(fld.nComponents);
        arr->SetNumberOfTuples(n);
        double* dst = arr->GetPointer(0);
        const long len = n*fld.nComponents;
        for (long i = 0; i < len; ++i)
        {
            dst[i] = fld.data[i];
        }
        data->AddArray(arr);
    }
}


template<class DataSet>
void Foam::vtkFileWriter::addTimeValue(DataSet* data, const double time)
{
    auto timeValue = vtkSmartPointer<vtkDoubleArray>::New();
    timeValue->SetName("TimeValue");
    timeValue->SetNumberOfTuples(1);
    timeValue->SetValue(0, time);
    data->GetFieldData()->AddArray(timeValue);
}


template<class Writer, class DataSet>
bool Foam::vtkFileWriter::writeXml(DataSet* data, const std::string& path)
{
    auto writer = vtkSmartPointer<Writer>::New();
    writer->SetFileName(path.c_str());
    writer->SetInputData(data);
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
    return writer->Write() == 1;
}


template<class Writer, class DataSet>
std::string Foam::vtkFileWriter::writeTime
(
    DataSet* data,
    const std::string& timeName,
    const double time
)
{
    ::mkdir(dir_.c_str(), 0755);
    const std::string fileName = name_ + "_" + timeName + "." + ext_;

    addTimeValue(data, time);

    if (!writeXml<Writer>(data, dir_ + "/" + fileName))
    {
        return std::string();
    }

    series_.add(fileName, time);

    return dir_ + "/" + fileName;
}


inline std::string Foam::vtkFileWriter::summaryArrays
(
    const std::vector<field>& fields
)
{
    std::string text;
    for (const field& fld : fields)
    {
        text += "      <PDataArray type=\"Float64\" Name=\"" + fld.name
            + "\" NumberOfComponents=\"" + std::to_string(fld.nComponents)
            + "\"/>\n";
    }
    return text;
}


inline bool Foam::vtkFileWriter::writeSummary
(
    const std::string& summary,
    const std::string& text,
    const double time
)
{
    const std::string tmp = dir_ + "/" + summary + ".tmp";
    {
        std::ofstream os(tmp);
        os  << text;
        if (!os.good())
        {
            return false;
        }
    }
    if (std::rename(tmp.c_str(), (dir_ + "/" + summary).c_str()) != 0)
    {
        return false;
    }
    series_.add(summary, time);
    return true;
}


#endif

// ************************************************************************* //
