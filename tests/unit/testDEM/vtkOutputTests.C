/*---------------------------------------------------------------------------*\
  lbmDemFoam: particle VTK output read back with VTK's own reader
\*---------------------------------------------------------------------------*/

#include "particleVtkWriter.H"

#include <vtkSmartPointer.h>
#include <vtkXMLPolyDataReader.h>
#include <vtkPolyData.h>
#include <vtkPointData.h>
#include <vtkDataArray.h>

#include <gtest/gtest.h>
#include <fstream>
#include <sstream>
#include <cstdlib>

TEST(VtkOutput, PolyDataReadsBackExactly)
{
    char tmpl[] = "/tmp/demVtkTestXXXXXX";
    const std::string dir = std::string(mkdtemp(tmpl)) + "/VTK";

    const long n = 5;
    std::vector<double> x(3*n), D(n), v(3*n);
    for (long i = 0; i < n; ++i)
    {
        x[3*i] = 1e-4*i;
        x[3*i + 1] = -2e-4*i;
        x[3*i + 2] = 0.125;
        D[i] = 1e-4 + 1e-6*i;
        v[3*i] = 0.5*i;
        v[3*i + 1] = 1;
        v[3*i + 2] = -0.25;
    }

    {
        Foam::dem::particleVtkWriter w(dir, "particles", 0);
        w.write("0.1", 0.1, n, x.data(), {{"diameter", 1, D.data()}});
        w.write("0.2", 0.2, n, x.data(), {{"diameter", 1, D.data()}});
    }
    // A restart at 0.1 drops the later entry, then adds its own
    Foam::dem::particleVtkWriter w(dir, "particles", 0.1);
    const std::string file = w.write
    (
        "0.3", 0.3, n, x.data(),
        {{"diameter", 1, D.data()}, {"velocity", 3, v.data()}}
    );

    auto reader = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    reader->SetFileName(file.c_str());
    reader->Update();
    vtkPolyData* poly = reader->GetOutput();
    ASSERT_NE(poly, nullptr);
    ASSERT_EQ(poly->GetNumberOfPoints(), n);
    EXPECT_EQ(poly->GetNumberOfVerts(), n);

    vtkDataArray* d = poly->GetPointData()->GetArray("diameter");
    vtkDataArray* u = poly->GetPointData()->GetArray("velocity");
    ASSERT_NE(d, nullptr);
    ASSERT_NE(u, nullptr);
    EXPECT_EQ(u->GetNumberOfComponents(), 3);
    for (long i = 0; i < n; ++i)
    {
        double p[3];
        poly->GetPoint(i, p);
        for (int k = 0; k < 3; ++k)
        {
            EXPECT_EQ(p[k], x[3*i + k]);
            EXPECT_EQ(u->GetComponent(i, k), v[3*i + k]);
        }
        EXPECT_EQ(d->GetTuple1(i), D[i]);
    }

    std::ifstream is(w.seriesFile());
    std::stringstream ss;
    ss << is.rdbuf();
    const std::string series = ss.str();
    EXPECT_NE(series.find("particles_0.1.vtp"), std::string::npos);
    EXPECT_EQ(series.find("particles_0.2.vtp"), std::string::npos);
    EXPECT_NE(series.find("particles_0.3.vtp"), std::string::npos);
}


// ************************************************************************* //
