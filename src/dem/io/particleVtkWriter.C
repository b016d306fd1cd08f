/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "particleVtkWriter.H"
#include "vtkFileWriterTemplates.H"

#include <vtkPolyData.h>
#include <vtkPoints.h>
#include <vtkCellArray.h>
#include <vtkPointData.h>
#include <vtkXMLPolyDataWriter.h>

#include <sys/stat.h>

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

vtkPolyData* Foam::dem::particleVtkWriter::polyData
(
    const long n,
    const double* points,
    const std::vector<field>& fields
)
{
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

    vtkPolyData* poly = vtkPolyData::New();
    poly->SetPoints(pts);
    poly->SetVerts(verts);
    addFields(poly->GetPointData(), fields, n);
    return poly;
}


std::string Foam::dem::particleVtkWriter::write
(
    const std::string& timeName,
    const double time,
    const long n,
    const double* points,
    const std::vector<field>& fields
)
{
    auto poly = vtkSmartPointer<vtkPolyData>::Take(polyData(n, points, fields));
    return writeTime<vtkXMLPolyDataWriter>(poly.Get(), timeName, time);
}


std::string Foam::dem::particleVtkWriter::writePiece
(
    const std::string& timeName,
    const double time,
    const long n,
    const double* points,
    const std::vector<field>& fields,
    const int rank,
    const int nRanks
)
{
    const std::string stem = name_ + "_" + timeName;
    ::mkdir(dir_.c_str(), 0755);
    ::mkdir((dir_ + "/" + stem).c_str(), 0755);

    auto poly = vtkSmartPointer<vtkPolyData>::Take(polyData(n, points, fields));
    addTimeValue(poly.Get(), time);
    const std::string piece =
        dir_ + "/" + stem + "/" + name_ + "_" + std::to_string(rank) + ".vtp";
    if (!writeXml<vtkXMLPolyDataWriter>(poly.Get(), piece))
    {
        return std::string();
    }
    if (rank != 0)
    {
        return piece;
    }

    // The summary (the XML layout of VTK's PPolyData format, which its
    // parallel writer would write through its own MPI controller)
    std::string text =
        "<?xml version=\"1.0\"?>\n"
        "<VTKFile type=\"PPolyData\" version=\"1.0\""
        " byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
        "  <PPolyData GhostLevel=\"0\">\n    <PPointData>\n"
      + summaryArrays(fields)
      + "    </PPointData>\n    <PPoints>\n"
        "      <PDataArray type=\"Float64\" Name=\"Points\""
        " NumberOfComponents=\"3\"/>\n    </PPoints>\n";
    for (int r = 0; r < nRanks; ++r)
    {
        text += "    <Piece Source=\"" + stem + "/" + name_ + "_"
            + std::to_string(r) + ".vtp\"/>\n";
    }
    text += "  </PPolyData>\n</VTKFile>\n";
    if (!writeSummary(stem + ".pvtp", text, time))
    {
        return std::string();
    }
    return piece;
}


// ************************************************************************* //
