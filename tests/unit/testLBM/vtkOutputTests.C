/*---------------------------------------------------------------------------*\
  lbmDemFoam: VTK output read back with VTK's own reader
\*---------------------------------------------------------------------------*/

#include "latticeVtkWriter.H"

#include <vtkSmartPointer.h>
#include <vtkXMLImageDataReader.h>
#include <vtkImageData.h>
#include <vtkCellData.h>
#include <vtkFieldData.h>
#include <vtkDataArray.h>

#include <gtest/gtest.h>
#include <fstream>
#include <sstream>
#include <cstdlib>
#include <unistd.h>

TEST(VtkOutput, ImageDataReadsBackExactly)
{
    char tmpl[] = "/tmp/lbmVtkTestXXXXXX";
    const std::string dir = std::string(mkdtemp(tmpl)) + "/VTK";

    const int n[3] = {3, 4, 5};
    const int nCells = n[0]*n[1]*n[2];
    std::vector<double> rho(nCells), U(3*nCells);
    for (int c = 0; c < nCells; ++c)
    {
        rho[c] = 1000 + 0.125*c;
        U[3*c] = 1e-3*c;
        U[3*c + 1] = -2e-3*c;
        U[3*c + 2] = 0.5;
    }

    Foam::lbm::latticeVtkWriter writer(dir, "fluid", 0);
    writer.write("0.1", 0.1, n, 2e-5, {{"rho", 1, rho.data()}, {"U", 3, U.data()}});
    const std::string file =
        writer.write("0.2", 0.2, n, 2e-5, {{"rho", 1, rho.data()}, {"U", 3, U.data()}});

    auto reader = vtkSmartPointer<vtkXMLImageDataReader>::New();
    reader->SetFileName(file.c_str());
    reader->Update();
    vtkImageData* image = reader->GetOutput();
    ASSERT_NE(image, nullptr);

    int dims[3];
    image->GetDimensions(dims);
    EXPECT_EQ(dims[0], n[0] + 1);
    EXPECT_EQ(dims[1], n[1] + 1);
    EXPECT_EQ(dims[2], n[2] + 1);
    EXPECT_DOUBLE_EQ(image->GetSpacing()[2], 2e-5);

    vtkDataArray* r = image->GetCellData()->GetArray("rho");
    vtkDataArray* u = image->GetCellData()->GetArray("U");
    ASSERT_NE(r, nullptr);
    ASSERT_NE(u, nullptr);
    ASSERT_EQ(r->GetNumberOfTuples(), nCells);
    EXPECT_EQ(u->GetNumberOfComponents(), 3);
    for (int c = 0; c < nCells; ++c)
    {
        EXPECT_EQ(r->GetComponent(c, 0), rho[c]);
        for (int d = 0; d < 3; ++d)
        {
            EXPECT_EQ(u->GetComponent(c, d), U[3*c + d]);
        }
    }

    vtkDataArray* t = image->GetFieldData()->GetArray("TimeValue");
    ASSERT_NE(t, nullptr);
    EXPECT_DOUBLE_EQ(t->GetComponent(0, 0), 0.2);

    // The series file lists both times, in order
    std::ifstream is(writer.seriesFile());
    std::stringstream ss;
    ss << is.rdbuf();
    const std::string series = ss.str();
    const auto p1 = series.find("fluid_0.1.vti");
    const auto p2 = series.find("fluid_0.2.vti");
    EXPECT_NE(p1, std::string::npos) << series;
    EXPECT_NE(p2, std::string::npos) << series;
    EXPECT_LT(p1, p2);

    // A restart at t = 0.1 keeps only the entries up to 0.1
    Foam::lbm::latticeVtkWriter restarted(dir, "fluid", 0.1);
    restarted.write("0.15", 0.15, n, 2e-5, {{"rho", 1, rho.data()}});
    std::ifstream is2(restarted.seriesFile());
    std::stringstream ss2;
    ss2 << is2.rdbuf();
    EXPECT_EQ(ss2.str().find("fluid_0.2.vti"), std::string::npos) << ss2.str();
    EXPECT_NE(ss2.str().find("fluid_0.15.vti"), std::string::npos);
}

// ************************************************************************* //
