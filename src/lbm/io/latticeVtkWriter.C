/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "latticeVtkWriter.H"

#include <vtkSmartPointer.h>
#include <vtkImageData.h>
#include <vtkDoubleArray.h>
#include <vtkCellData.h>
#include <vtkFieldData.h>
#include <vtkXMLImageDataWriter.h>

#include <sys/stat.h>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::lbm::latticeVtkWriter::latticeVtkWriter
(
    const std::string& dir,
    const std::string& name,
    const double startTime
)
:
    dir_(dir),
    name_(name),
    series_(dir + "/" + name + ".vti.series", startTime)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

std::string Foam::lbm::latticeVtkWriter::seriesFile() const
{
    return series_.file();
}


std::string Foam::lbm::latticeVtkWriter::write
(
    const std::string& timeName,
    const double time,
    const int n[3],
    const double dx,
    const std::vector<field>& fields
)
{
    ::mkdir(dir_.c_str(), 0755);

    const std::string fileName = name_ + "_" + timeName + ".vti";
    const vtkIdType nCells = vtkIdType(n[0])*n[1]*n[2];

    auto image = vtkSmartPointer<vtkImageData>::New();
    image->SetDimensions(n[0] + 1, n[1] + 1, n[2] + 1);
    image->SetSpacing(dx, dx, dx);
    image->SetOrigin(0, 0, 0);

    for (const field& fld : fields)
    {
        auto arr = vtkSmartPointer<vtkDoubleArray>::New();
        arr->SetName(fld.name.c_str());
        arr->SetNumberOfComponents(fld.nComponents);
        arr->SetNumberOfTuples(nCells);
        double* dst = arr->GetPointer(0);
        const vtkIdType len = nCells*fld.nComponents;
        for (vtkIdType i = 0; i < len; ++i)
        {
            dst[i] = fld.data[i];
        }
        image->GetCellData()->AddArray(arr);
    }

    auto timeValue = vtkSmartPointer<vtkDoubleArray>::New();
    timeValue->SetName("TimeValue");
    timeValue->SetNumberOfTuples(1);
    timeValue->SetValue(0, time);
    image->GetFieldData()->AddArray(timeValue);

    auto writer = vtkSmartPointer<vtkXMLImageDataWriter>::New();
    writer->SetFileName((dir_ + "/" + fileName).c_str());
    writer->SetInputData(image);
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
