/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "latticeVtkWriter.H"
#include "vtkFileWriterTemplates.H"

#include <vtkImageData.h>
#include <vtkCellData.h>
#include <vtkXMLImageDataWriter.h>

#include <sstream>
#include <sys/stat.h>

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

vtkImageData* Foam::lbm::latticeVtkWriter::image
(
    const int n[3],
    const int o[3],
    const double dx,
    const std::vector<field>& fields
)
{
    // Extent in whole-lattice point indices: a parallel run's pieces tile
    // one image
    vtkImageData* image = vtkImageData::New();
    image->SetExtent(o[0], o[0] + n[0], o[1], o[1] + n[1], o[2], o[2] + n[2]);
    image->SetSpacing(dx, dx, dx);
    image->SetOrigin(0, 0, 0);
    addFields(image->GetCellData(), fields, long(n[0])*n[1]*n[2]);
    return image;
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
    const int o[3] = {0, 0, 0};
    auto whole = vtkSmartPointer<vtkImageData>::Take(image(n, o, dx, fields));
    return writeTime<vtkXMLImageDataWriter>(whole.Get(), timeName, time);
}


std::string Foam::lbm::latticeVtkWriter::writePiece
(
    const std::string& timeName,
    const double time,
    const int n[3],
    const int o[3],
    const double dx,
    const std::vector<field>& fields,
    const int rank,
    const std::vector<std::array<int, 6>>& blocks
)
{
    const std::string stem = name_ + "_" + timeName;
    ::mkdir(dir_.c_str(), 0755);
    ::mkdir((dir_ + "/" + stem).c_str(), 0755);

    auto block = vtkSmartPointer<vtkImageData>::Take(image(n, o, dx, fields));
    addTimeValue(block.Get(), time);

    const std::string piece =
        dir_ + "/" + stem + "/" + name_ + "_" + std::to_string(rank) + ".vti";
    if (!writeXml<vtkXMLImageDataWriter>(block.Get(), piece))
    {
        return std::string();
    }
    if (rank != 0)
    {
        return piece;
    }

    // The summary: VTK's parallel writer would gather the extents through
    // its own MPI controller; the blocks are known here, so rank 0 lists
    // them (the XML layout of VTK's PImageData format)
    int whole[3] = {0, 0, 0};
    for (const std::array<int, 6>& b : blocks)
    {
        for (int d = 0; d < 3; ++d)
        {
            whole[d] = std::max(whole[d], b[d] + b[3 + d]);
        }
    }
    std::ostringstream os;
    os.precision(17);
    os  << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"PImageData\" version=\"1.0\""
        << " byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
        << "  <PImageData WholeExtent=\"0 " << whole[0] << " 0 "
        << whole[1] << " 0 " << whole[2] << "\" GhostLevel=\"0\""
        << " Origin=\"0 0 0\" Spacing=\"" << dx << " " << dx << " "
        << dx << "\">\n    <PCellData>\n" << summaryArrays(fields)
        << "    </PCellData>\n";
    for (std::size_t r = 0; r < blocks.size(); ++r)
    {
        const std::array<int, 6>& b = blocks[r];
        os  << "    <Piece Extent=\"";
        for (int d = 0; d < 3; ++d)
        {
            os  << (d ? " " : "") << b[d] << " " << b[d] + b[3 + d];
        }
        os  << "\" Source=\"" << stem << "/" << name_ << "_" << r
            << ".vti\"/>\n";
    }
    os  << "  </PImageData>\n</VTKFile>\n";
    if (!writeSummary(stem + ".pvti", os.str(), time))
    {
        return std::string();
    }

    return piece;
}


// ************************************************************************* //
