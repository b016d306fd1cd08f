/*---------------------------------------------------------------------------*\
  lbmDemFoam: the random packing (createParticles) and contact clusters
\*---------------------------------------------------------------------------*/

#include "demTestTools.H"
#include "randomPacking.H"
#include "contactClusters.H"
#include <gtest/gtest.h>

using namespace Foam;

namespace
{

const double Dmax = 1e-4;

boxDomain shearDomain(const double Lxy, const double Lz)
{
    List<boxDomain::wall> walls(2);
    walls[0].name = "bottom";
    walls[0].face = 4;
    walls[0].U = Zero;
    walls[1].name = "top";
    walls[1].face = 5;
    walls[1].U = Zero;
    FixedList<bool, 3> periodic({true, true, false});
    return boxDomain(vector(Lxy, Lxy, Lz), periodic, walls);
}


// Largest overlap/D over all pairs and walls, by brute force
double worstOverlap(const dem::particleCloud& c, const boxDomain& d)
{
    const vector& L = d.L();
    double worst = 0;
    for (label i = 0; i < c.size(); ++i)
    {
        const double r = c.radius[i];
        worst = std::max(worst, (r - c.x[i].z())/(2*r));
        worst = std::max(worst, (r - (L.z() - c.x[i].z()))/(2*r));
        for (label j = i + 1; j < c.size(); ++j)
        {
            vector dx(c.x[i] - c.x[j]);
            dx.x() -= L.x()*std::rint(dx.x()/L.x());
            dx.y() -= L.y()*std::rint(dx.y()/L.y());
            const double delta = r + c.radius[j] - mag(dx);
            worst = std::max(worst, delta/(2*std::min(r, c.radius[j])));
        }
    }
    return worst;
}

} // End anonymous namespace


TEST(Packing, ReachesPhiWithoutOverlapReproducibly)
{
    const boxDomain d(shearDomain(8*Dmax, 10*Dmax));
    const double Vmax = constant::mathematical::pi/6*pow3(Dmax);

    for (const double phi : {0.3, 0.55, 0.60})
    {
        dem::randomPacking::settings s;
        s.Dmax = Dmax;
        s.phi = phi;
        s.seed = 11;
        dem::particleCloud a, b, c;
        const auto ra = dem::randomPacking(d, s).generate(a);
        dem::randomPacking(d, s).generate(b);
        s.seed = 12;
        dem::randomPacking(d, s).generate(c);

        std::cout
            << "    phi " << phi << ": " << ra.nParticles << " particles, phi "
            << ra.phi << ", largest overlap " << ra.maxOverlap << " D, "
            << ra.iterations << " iterations, " << ra.seconds << " s"
            << std::endl;

        EXPECT_TRUE(ra.converged);
        EXPECT_LT(std::abs(ra.phi - phi), Vmax/d.volume());
        EXPECT_LT(worstOverlap(a, d), 1e-3);

        double Dlo = GREAT, Dhi = 0;
        for (const double r : a.radius)
        {
            Dlo = min(Dlo, 2*r);
            Dhi = max(Dhi, 2*r);
        }
        EXPECT_GE(Dlo, 0.8*Dmax);
        EXPECT_LE(Dhi, Dmax);
        EXPECT_LT(Dlo, 0.82*Dmax);
        EXPECT_GT(Dhi, 0.98*Dmax);

        label same = 0, differ = 0;
        forAll(a.x, i)
        {
            same += (a.x[i] == b.x[i]);
        }
        forAll(c.x, i)
        {
            differ += (i < a.size() && a.x[i] != c.x[i]);
        }
        EXPECT_EQ(same, a.size()) << "same seed, same packing";
        EXPECT_GT(differ, a.size()/2) << "another seed, another packing";
    }
}


TEST(Packing, RefusesUnreachablePhi)
{
    const boxDomain d(shearDomain(6*Dmax, 6*Dmax));
    dem::randomPacking::settings s;
    s.Dmax = Dmax;
    s.phi = 0.68;
    s.maxIterations = 20000;
    dem::particleCloud c;
    const auto r = dem::randomPacking(d, s).generate(c);
    EXPECT_FALSE(r.converged);
    EXPECT_GT(r.maxOverlap, 1e-3);
}


TEST(Clusters, UnionFindSizes)
{
    // 0-1-2 and 3-4, 5 alone
    const List<labelPair> pairs({{0, 1}, {2, 1}, {4, 3}, {0, 2}});
    labelList sizes(functionObjects::contactClusters::clusterSizes(6, pairs));
    Foam::sort(sizes);
    EXPECT_EQ(sizes, labelList({1, 2, 3}));
}


TEST(Clusters, ChainAcrossPeriodicBoundaryIsOneCluster)
{
    // A chain of touching spheres along x through the periodic face
    demTest::system sys
    (
        "rho 1165; L (5e-4 5e-4 5e-4); periodic (x y z);"
        " contactModel { type linear; kn 1000; restitution 0.7; mu 0.5; }"
    );
    dem::particleCloud& c = sys.cloud();
    const label n = 4;
    c.setSize(n);
    c.id = identity(n);
    c.radius = 0.5e-4;
    // x = 4.3, 0.2, 1.19, 2.18 (x 1e-4): touching, the first pair across x = 0
    const double xs[n] = {4.3e-4, 0.2e-4 + 0.0, 1.19e-4, 2.18e-4};
    for (label i = 0; i < n; ++i)
    {
        c.x[i] = vector(xs[i], 2.5e-4, 2.5e-4);
    }
    sys().initialise();

    DynamicList<labelPair> pairs;
    labelList wall;
    sys().contacts(pairs, wall);
    EXPECT_EQ(pairs.size(), 3);
    const labelList sizes(functionObjects::contactClusters::clusterSizes(n, pairs));
    EXPECT_EQ(sizes.size(), 1);
    EXPECT_EQ(sizes[0], n);
}


// ************************************************************************* //
