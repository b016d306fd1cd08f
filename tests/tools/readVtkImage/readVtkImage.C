/*---------------------------------------------------------------------------*\
  lbmDemFoam: test tool
-------------------------------------------------------------------------------
Description
    Reads a VTK XML image-data file (.vti), or a parallel run's summary of
    pieces (.pvti) as one image, with VTK's own reader and prints
    its dimensions, spacing, time value and one cell array as text, one
    cell per line (x fastest):
    \verbatim
    dims nx ny nz
    spacing dx dy dz
    time t
    <cell index> <component 0> [<component 1> ...]
    \endverbatim

Usage
    readVtkImage <file.vti|file.pvti> <array name>

\*---------------------------------------------------------------------------*/

#include <vtkSmartPointer.h>
#include <vtkXMLImageDataReader.h>
#include <vtkXMLPImageDataReader.h>
#include <string>
#include <vtkImageData.h>
#include <vtkCellData.h>
#include <vtkFieldData.h>
#include <vtkDataArray.h>
#include <cstdio>

int main(int argc, char** argv)
{
    if (argc != 3)
    {
        std::fprintf(stderr, "Usage: %s <file.vti> <array name>\n", argv[0]);
        return 2;
    }

    const std::string file(argv[1]);
    const bool pieces =
        file.size() > 5 && file.compare(file.size() - 5, 5, ".pvti") == 0;
    auto serial = vtkSmartPointer<vtkXMLImageDataReader>::New();
    auto parallel = vtkSmartPointer<vtkXMLPImageDataReader>::New();
    vtkXMLReader* reader =
        pieces
      ? static_cast<vtkXMLReader*>(parallel.Get())
      : static_cast<vtkXMLReader*>(serial.Get());
    if (!reader->CanReadFile(argv[1]))
    {
        std::fprintf(stderr, "Cannot read %s as VTK image data\n", argv[1]);
        return 1;
    }
    reader->SetFileName(argv[1]);
    reader->Update();
    vtkImageData* image =
        pieces ? parallel->GetOutput() : serial->GetOutput();

    int dims[3];
    image->GetDimensions(dims);
    const double* h = image->GetSpacing();
    std::printf("dims %d %d %d\n", dims[0] - 1, dims[1] - 1, dims[2] - 1);
    std::printf("spacing %.17g %.17g %.17g\n", h[0], h[1], h[2]);

    vtkDataArray* t = image->GetFieldData()->GetArray("TimeValue");
    if (t)
    {
        std::printf("time %.17g\n", t->GetComponent(0, 0));
    }

    vtkDataArray* a = image->GetCellData()->GetArray(argv[2]);
    if (!a)
    {
        std::fprintf(stderr, "No cell array %s in %s\n", argv[2], argv[1]);
        return 1;
    }
    for (vtkIdType c = 0; c < a->GetNumberOfTuples(); ++c)
    {
        std::printf("%lld", static_cast<long long>(c));
        for (int d = 0; d < a->GetNumberOfComponents(); ++d)
        {
            std::printf(" %.17g", a->GetComponent(c, d));
        }
        std::printf("\n");
    }
    return 0;
}
