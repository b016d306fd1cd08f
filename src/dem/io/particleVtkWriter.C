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
    addFields(poly->GetPointData(), fields, n);

    return writeTime<vtkXMLPolyDataWriter>(poly.Get(), timeName, time);
}


// ************************************************************************* //
