/*---------------------------------------------------------------------------*\
  lbmDemFoam: test tool
-------------------------------------------------------------------------------
Description
    Reads a VTK XML poly-data file of particles (.vtp), or the summary of a
    split run's pieces (.pvtp) as one data set, with VTK's own reader and
    prints its number of points, the time value, and of its "id" array the
    smallest, the largest and the number of distinct values:
    \verbatim
    points <n>
    time <t>
    ids <min> <max> <distinct>
    \endverbatim

Usage
    readVtkParticles <file.vtp|file.pvtp>

\*---------------------------------------------------------------------------*/

#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkXMLPPolyDataReader.h>
#include <vtkPolyData.h>
#include <vtkPointData.h>
#include <vtkFieldData.h>
#include <vtkDataArray.h>
#include <cstdio>
#include <set>
#include <string>

int main(int argc, char** argv)
{
    if (argc != 2)
    {
        std::fprintf(stderr, "Usage: %s <file.vtp|file.pvtp>\n", argv[0]);
        return 2;
    }

    const std::string file(argv[1]);
    const bool pieces =
        file.size() > 5 && file.compare(file.size() - 5, 5, ".pvtp") == 0;
    auto serial = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    auto parallel = vtkSmartPointer<vtkXMLPPolyDataReader>::New();
    vtkXMLReader* reader =
        pieces
      ? static_cast<vtkXMLReader*>(parallel.Get())
      : static_cast<vtkXMLReader*>(serial.Get());
    if (!reader->CanReadFile(argv[1]))
    {
        std::fprintf(stderr, "Cannot read %s as VTK poly data\n", argv[1]);
        return 1;
    }
    reader->SetFileName(argv[1]);
    reader->Update();
    vtkPolyData* poly = pieces ? parallel->GetOutput() : serial->GetOutput();

    std::printf("points %lld\n", static_cast<long long>(poly->GetNumberOfPoints()));
    vtkDataArray* t = poly->GetFieldData()->GetArray("TimeValue");
    std::printf("time %.17g\n", t ? t->GetTuple1(0) : -1.0);

    vtkDataArray* id = poly->GetPointData()->GetArray("id");
    if (!id)
    {
        std::fprintf(stderr, "No id array in %s\n", argv[1]);
        return 1;
    }
    std::set<long> ids;
    for (vtkIdType i = 0; i < id->GetNumberOfTuples(); ++i)
    {
        ids.insert(static_cast<long>(id->GetTuple1(i)));
    }
    std::printf
    (
        "ids %ld %ld %zu\n",
        ids.empty() ? -1L : *ids.begin(), ids.empty() ? -1L : *ids.rbegin(),
        ids.size()
    );
    return 0;
}
