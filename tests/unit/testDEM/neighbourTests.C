/*---------------------------------------------------------------------------*\
  lbmDemFoam: neighbour list and contact history: completeness under shear,
  periodic images, history across list rebuilds and particle sorts, exact
  restart through the state streams with two threads
\*---------------------------------------------------------------------------*/

#include "demTestTools.H"
#include "randomPacking.H"
#include "OStringStream.H"
#include "IStringStream.H"
#include <gtest/gtest.h>
#include <sstream>
#include <omp.h>

using namespace Foam;

namespace
{

const double Dmax = 1e-4;

std::string shearBox(const double Lxy, const double Lz, const std::string& extra = "")
{
    std::ostringstream os;
    os  << "rho 1165; L (" << Lxy << " " << Lxy << " " << Lz << ");"
        << " periodic (x y); walls { bottom { face zMin; }"
        << " top { face zMax; U (" << 3000*Lz << " 0 0); } }"
        << " contactModel { type linear; kn 1000; restitution 0.7; mu 0.5; }"
        << extra;
    return os.str();
}


void pack(demTest::system& sys, const double phi, const label seed)
{
    dem::randomPacking::settings s;
    s.Dmax = Dmax;
    s.phi = phi;
    s.seed = seed;
    dem::randomPacking(sys().domain(), s).generate(sys.cloud());
    const double Lz = sys().domain().L().z();
    for (label i = 0; i < sys.cloud().size(); ++i)
    {
        sys.cloud().v[i] = vector(3000*sys.cloud().x[i].z(), 0, 0);
    }
    (void)Lz;
    sys().initialise();
}


// Touching pairs by brute force over all pairs (minimum image)
label bruteForceContacts(const dem::demSolver& s)
{
    const dem::particleCloud& c = s.cloud();
    const vector& L = s.domain().L();
    // (written out here, independent of the box's own rule)
    vector invL(Zero);
    for (direction k = 0; k < 3; ++k)
    {
        invL[k] = s.domain().periodic(k) ? 1/L[k] : 0;
    }
    label n = 0;
    for (label i = 0; i < c.size(); ++i)
    {
        for (label j = i + 1; j < c.size(); ++j)
        {
            vector d(c.x[i] - c.x[j]);
            for (direction k = 0; k < 3; ++k)
            {
                d[k] -= L[k]*std::rint(d[k]*invL[k]);
            }
            n += magSqr(d) < sqr(c.radius[i] + c.radius[j]);
        }
    }
    return n;
}

} // End anonymous namespace


TEST(NeighbourList, CompleteUnderShear)
{
    demTest::system sys(shearBox(6*Dmax, 8*Dmax, " skin 0.05; sortInterval 3;"));
    pack(sys, 0.58, 5);
    label checked = 0, maxContacts = 0;
    for (label k = 0; k < 3000; ++k)
    {
        sys().step(sys().deltaT());
        if (k % 50 == 0)
        {
            ASSERT_EQ(sys().nPairContacts(), bruteForceContacts(sys()))
                << "step " << k;
            maxContacts = max(maxContacts, sys().nPairContacts());
            ++checked;
        }
    }
    EXPECT_GT(sys().neighbours().nBuilds(), 10) << "the list must rebuild";
    EXPECT_GT(maxContacts, 0);
    EXPECT_EQ(checked, 60);
}


TEST(NeighbourList, PeriodicImageGivesTheSameForce)
{
    auto pairForce = [](const double xc)
    {
        demTest::system sys
        (
            "rho 1165; L (1e-3 5e-4 5e-4); periodic (x y z);"
            " contactModel { type linear; kn 1000; restitution 0.7; mu 0.5; }"
        );
        dem::particleCloud& c = sys.cloud();
        c.setSize(2);
        c.id = identity(2);
        c.radius = 0.5e-4;
        c.x[0] = vector(xc - 0.495e-4, 2.5e-4, 2.5e-4);
        c.x[1] = vector(xc + 0.495e-4, 2.6e-4, 2.5e-4);
        c.v[0] = vector(0.01, 0.02, 0);
        c.omega[1] = vector(0, 0, 100);
        sys().initialise();
        for (int k = 0; k < 5; ++k)
        {
            sys().step(sys().deltaT());
        }
        const label a = (sys.cloud().id[0] == 0 ? 0 : 1);
        return sys.cloud().f[a];
    };

    // Across the periodic face at x = 0 and in the middle of the box
    const vector fAcross = pairForce(0);
    const vector fInside = pairForce(5e-4);
    EXPECT_GT(mag(fInside), 0);
    EXPECT_LT(mag(fAcross - fInside), 1e-9*mag(fInside));
}


TEST(NeighbourList, HistorySurvivesRebuildsAndSorts)
{
    // Two spheres pressed together (external forces) and sheared past
    // each other: the contact slides and sticks over many skins. A small
    // skin with a sort at every build must give exactly the run whose
    // list is never rebuilt (huge skin).
    auto run = [](const std::string& listOpts, label& builds)
    {
        demTest::system sys
        (
            "rho 1165; L (2e-3 2e-3 2e-3); periodic (x y z);"
            " contactModel { type linear; kn 1000; restitution 0.7; mu 0.5; }"
          + listOpts
        );
        dem::particleCloud& c = sys.cloud();
        c.setSize(2);
        c.id = identity(2);
        c.radius = 0.5e-4;
        c.x[0] = vector(1e-3, 1e-3, 1e-3 - 0.4999e-4);
        c.x[1] = vector(1e-3, 1e-3, 1e-3 + 0.4999e-4);
        sys().initialise();
        vectorField tangential;
        for (label k = 0; k < 4000; ++k)
        {
            // Press together and drive tangentially (alternating, so that
            // the contact both slides and sticks)
            const double s = (k/500) % 2 ? 1 : -1;
            dem::particleCloud& cc = sys.cloud();
            forAll(cc.id, i)
            {
                const double sign = (cc.id[i] == 0 ? 1 : -1);
                cc.fExt[i] = vector(s*sign*2e-5, 0, sign*1e-5);
            }
            sys().step(sys().deltaT());
            const label a = (cc.id[0] == 0 ? 0 : 1);
            tangential.append(vector(cc.f[a].x(), cc.f[a].y(), 0));
        }
        builds = sys().neighbours().nBuilds();
        return tangential;
    };

    label b1 = 0, b2 = 0;
    const vectorField f1(run(" skin 0.02; sortInterval 1;", b1));
    const vectorField f2(run(" skin 5; sortInterval 1;", b2));
    EXPECT_GT(b1, 20);
    EXPECT_EQ(b2, 1);
    label differ = 0;
    double fmax = 0;
    forAll(f1, k)
    {
        differ += (f1[k] != f2[k]);
        fmax = max(fmax, mag(f2[k]));
    }
    EXPECT_GT(fmax, 1e-6) << "the contact must carry tangential force";
    EXPECT_EQ(differ, 0);
}


TEST(NeighbourList, DensePackingHistorySurvivesRebuilds)
{
    // A sheared dense packing: a small skin with a sort at every build
    // (a rebuild every few steps) against a list that is never rebuilt.
    // Only the summation order differs, so the forces agree to round-off
    // amplified over a few hundred steps, not to the size of a history.
    auto run = [](const std::string& listOpts, label& builds)
    {
        demTest::system sys(shearBox(6*Dmax, 8*Dmax, listOpts));
        pack(sys, 0.58, 5);
        for (label k = 0; k < 300; ++k)
        {
            sys().step(sys().deltaT());
        }
        builds = sys().neighbours().nBuilds();
        const dem::particleCloud& c = sys.cloud();
        vectorField f(c.size());
        forAll(c.id, i) { f[c.id[i]] = c.f[i]; }
        return f;
    };

    label b1 = 0, b2 = 0;
    const vectorField f1(run(" skin 0.005; sortInterval 1;", b1));
    const vectorField f2(run(" skin 3; sortInterval 1;", b2));
    EXPECT_GT(b1, 30);
    EXPECT_EQ(b2, 1);
    double fmax = 0, dmax = 0;
    forAll(f1, i)
    {
        fmax = max(fmax, mag(f2[i]));
        dmax = max(dmax, mag(f1[i] - f2[i]));
    }
    std::cout << "    " << b1 << " builds: largest force difference "
        << dmax/fmax << " of the largest force" << std::endl;
    EXPECT_LT(dmax, 1e-6*fmax);
}


TEST(Walls, PlateForcesBalanceTheParticleMomentum)
{
    // Particle-particle forces cancel in pairs, so the change of the total
    // momentum is the time integral of the wall forces on the particles:
    // with velocity Verlet, dP = -sum dt (W_n + W_n+1)/2, W the force of
    // the particles on the walls
    demTest::system sys(shearBox(6*Dmax, 8*Dmax));
    pack(sys, 0.55, 4);
    const dem::particleCloud& c = sys.cloud();
    auto momentum = [&]()
    {
        vector P(Zero);
        forAll(c.v, i) { P += c.mass[i]*c.v[i]; }
        return P;
    };
    const double dt = sys().deltaT();
    const vector P0(momentum());
    vector impulse(Zero), Wold(Zero), scale(Zero);
    for (const vector& w : sys().wallForce()) { Wold += w; }
    for (label k = 0; k < 4000; ++k)
    {
        sys().step(dt);
        vector W(Zero);
        for (const vector& w : sys().wallForce()) { W += w; }
        impulse -= 0.5*dt*(Wold + W);
        scale += dt*cmptMag(W);
        Wold = W;
    }
    const vector dP(momentum() - P0);
    std::cout << "    momentum change x " << dP.x() << ", wall impulse x "
        << impulse.x() << ", mismatch " << mag(dP - impulse) << std::endl;
    EXPECT_GT(mag(dP), 1e-3*mag(scale)) << "the walls must act";
    EXPECT_LT(mag(dP - impulse), 1e-10*mag(scale));
}


TEST(NeighbourList, RestartThroughStateStreamsIsExact)
{
    const int threads = omp_get_max_threads();
    omp_set_num_threads(2);

    const std::string dict(shearBox(2e-3, 1e-3));
    auto positions = [](const dem::demSolver& s)
    {
        vectorField x(s.cloud().size());
        forAll(x, i) { x[s.cloud().id[i]] = s.cloud().x[i]; }
        return x;
    };

    demTest::system whole(dict);
    pack(whole, 0.55, 2);
    ASSERT_GE(whole.cloud().size(), 2000);
    ASSERT_EQ(whole().neighbours().threadStart().size(), 3);

    for (label k = 0; k < 100; ++k) whole().step(whole().deltaT());

    OStringStream ps(IOstream::BINARY), cs(IOstream::BINARY);
    whole().writeParticles(ps);
    whole().writeContacts(cs);

    for (label k = 0; k < 100; ++k) whole().step(whole().deltaT());

    demTest::system split(dict);
    {
        IStringStream pis(ps.str(), IOstream::BINARY);
        IStringStream cis(cs.str(), IOstream::BINARY);
        split().readParticles(pis);
        split().readContacts(cis);
    }
    for (label k = 0; k < 100; ++k) split().step(split().deltaT());

    omp_set_num_threads(threads);

    const vectorField a(positions(whole())), b(positions(split()));
    label differ = 0;
    forAll(a, i) { differ += (a[i] != b[i]); }
    EXPECT_EQ(differ, 0);
    EXPECT_EQ(whole().nSteps(), split().nSteps());
    EXPECT_EQ(whole().wallForce()[1], split().wallForce()[1]);
}


// ************************************************************************* //
