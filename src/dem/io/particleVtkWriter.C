/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "particleVtkWriter.H"

#include <vtkSmartPointer.h>
#include <vtkPolyData.h>
#include <vtkPoints.h>
#include <vtkCellArray.h>
#include <vtkDoubleArray.h>
#include <vtkPointData.h>
#include <vtkFieldData.h>
#include <vtkXMLPolyDataWriter.h>

#include <sys/stat.h>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::dem::particleVtkWriter::particleVtkWriter
(
    const std::string& dir,
    const std::string& name,
    const double startTime
)
:
    dir_(dir),
    name_(name),
    series_(dir + "/" + name + ".vtp.series", startTime)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

std::string Foam::dem::particleVtkWriter::write
(
    const std::string& timeName,
    const double time,
    const long n,
    const double* points,
    const std::vector<field>& fields
)
{
    ::mkdir(dir_.c_str(), 0755);

    const std::string fileName = name_ + "_" + timeName + ".vtp";

    auto pts = vtkSmartPointer<vtkPoints>::New();
    pts->SetDataTypeToDouble();
    pts->SetNumberOfPoints(n);
    for (long i = 0; i < n; ++i)
    {
        pts->SetPoint(i, points + 3*i);
    }

    auto verts = vtkSmartPointer<vtkCellArray>::New();
    for (long i = 0; i < n; ++i)
    {
        const vtkIdType id = i;
        verts->InsertNextCell(1, &id);
    }

    auto poly = vtkSmartPointer<vtkPolyData>::New();
    poly->SetPoints(pts);
    poly->SetVerts(verts);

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
        poly->GetPointData()->AddArray(arr);
    }

    auto timeValue = vtkSmartPointer<vtkDoubleArray>::New();
    timeValue->SetName("TimeValue");
    timeValue->SetNumberOfTuples(1);
    timeValue->SetValue(0, time);
    poly->GetFieldData()->AddArray(timeValue);

    auto writer = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
    writer->SetFileName((dir_ + "/" + fileName).c_str());
    writer->SetInputData(poly);
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
    if (writer->Write() != 1)
    {
        return std::string();
    }

    series_.add(fileName, time);

    return dir_ + "/" + fileName;
}


// ************************************************************************* //
