/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "latticeVtkWriter.H"
#include "vtkFileWriterTemplates.H"

#include <vtkImageData.h>
#include <vtkCellData.h>
#include <vtkXMLImageDataWriter.h>

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

std::string Foam::lbm::latticeVtkWriter::write
(
    const std::string& timeName,
    const double time,
    const int n[3],
    const double dx,
    const std::vector<field>& fields
)
{
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->SetDimensions(n[0] + 1, n[1] + 1, n[2] + 1);
    image->SetSpacing(dx, dx, dx);
    image->SetOrigin(0, 0, 0);
    addFields(image->GetCellData(), fields, long(n[0])*n[1]*n[2]);

    return writeTime<vtkXMLImageDataWriter>(image.Get(), timeName, time);
}


// ************************************************************************* //
