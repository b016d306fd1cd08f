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

#include <fstream>
#include <sstream>
#include <iomanip>
#include <regex>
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
    series_()
{
    // Keep the entries of an earlier run up to the restart time
    std::ifstream is(seriesFile());
    const std::regex entry
    (
        R"rx("name"\s*:\s*"([^"]+)"\s*,\s*"time"\s*:\s*([-+0-9.eE]+))rx"
    );
    std::string line;
    while (std::getline(is, line))
    {
        std::smatch m;
        if (std::regex_search(line, m, entry))
        {
            const double t = std::stod(m[2]);
            if (t <= startTime*(1 + 1e-12))
            {
                series_.emplace_back(m[1], t);
            }
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

std::string Foam::lbm::latticeVtkWriter::seriesFile() const
{
    return dir_ + "/" + name_ + ".vti.series";
}


bool Foam::lbm::latticeVtkWriter::writeSeries() const
{
    const std::string file = seriesFile();
    const std::string tmp = file + ".tmp";
    {
        std::ofstream os(tmp);
        os  << "{\n  \"file-series-version\" : \"1.0\",\n  \"files\" : [\n";
        for (std::size_t i = 0; i < series_.size(); ++i)
        {
            os  << "    { \"name\" : \"" << series_[i].first
                << "\", \"time\" : " << std::setprecision(12)
                << series_[i].second << " }"
                << (i + 1 < series_.size() ? "," : "") << "\n";
        }
        os  << "  ]\n}\n";
        if (!os.good())
        {
            return false;
        }
    }
    // Replace atomically: a crash never leaves a half-written series
    return std::rename(tmp.c_str(), file.c_str()) == 0;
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

    // Replace an entry of the same time (rewrite after restart)
    for (auto it = series_.begin(); it != series_.end(); )
    {
        it = (it->first == fileName ? series_.erase(it) : it + 1);
    }
    series_.emplace_back(fileName, time);
    writeSeries();

    return dir_ + "/" + fileName;
}


// ************************************************************************* //
