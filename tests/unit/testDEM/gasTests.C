/*---------------------------------------------------------------------------*\
  lbmDemFoam: many-particle tests in a periodic box: energy of an undamped
  frictionless gas, momentum conservation and determinism with threads
\*---------------------------------------------------------------------------*/

#include "demTestTools.H"
#include "randomPacking.H"
#include <gtest/gtest.h>
#include <random>
#include <sstream>
#include <omp.h>

using namespace Foam;

namespace
{

const double Dmax = 1e-4, kn = 1000;

// A periodic box of about n spheres at solid fraction phi, random
// velocities of rms speed u (zero total momentum)
std::string boxDict(const label n, const double phi, const std::string& model)
{
    const double V = n*dem::randomPacking::meanVolume(Dmax, 0.8)/phi;
    const double L = std::cbrt(V);
    std::ostringstream os;
    os  << "rho 1165; L (" << L << " " << L << " " << L << ");"
        << " periodic (x y z); contactModel { " << model << " }";
    return os.str();
}


void fill(demTest::system& sys, const double phi, const double u, const label seed)
{
    dem::randomPacking::settings s;
    s.Dmax = Dmax;
    s.phi = phi;
    s.seed = seed;
    dem::randomPacking(sys().domain(), s).generate(sys.cloud());

    dem::particleCloud& c = sys.cloud();
    std::mt19937_64 gen(seed);
    std::normal_distribution<double> g(0, u/std::sqrt(3.0));
    c.setMasses(1165);
    vector P(Zero);
    forAll(c.v, i)
    {
        c.v[i] = vector(g(gen), g(gen), g(gen));
        P += c.mass[i]*c.v[i];
    }
    // Zero total momentum
    c.v -= P/sum(c.mass);
    sys().initialise();
}


// Kinetic energy plus the elastic energy of the linear springs
double totalEnergy(const dem::demSolver& s)
{
    DynamicList<labelPair> pairs;
    labelList wallContacts;
    s.contacts(pairs, wallContacts);
    const dem::particleCloud& c = s.cloud();
    const vector& L = s.domain().L();
    double pe = 0;
    for (const labelPair& p : pairs)
    {
        vector d(c.x[p.first()] - c.x[p.second()]);
        for (direction k = 0; k < 3; ++k)
        {
            d[k] -= L[k]*std::rint(d[k]/L[k]);
        }
        const double delta = c.radius[p.first()] + c.radius[p.second()] - mag(d);
        pe += 0.5*kn*delta*delta;
    }
    return c.kineticEnergy() + pe;
}

} // End anonymous namespace


TEST(Gas, UndampedFrictionlessEnergyBounded)
{
    demTest::system sys
    (
        boxDict(300, 0.3, "type linear; kn 1000; dampingRatio 0; mu 0;")
    );
    fill(sys, 0.3, 1.0, 7);
    const label n = sys.cloud().size();
    const double dt = sys().deltaT();
    const double tc = sys().contactTime();

    const double E0 = totalEnergy(sys());
    double worst = 0, contactSteps = 0;
    const label nSteps = 40000;
    for (label k = 1; k <= nSteps; ++k)
    {
        sys().step(dt);
        contactSteps += sys().nPairContacts();
        if (k % 200 == 0)
        {
            worst = std::max(worst, std::abs(totalEnergy(sys()) - E0)/E0);
        }
    }
    const double drift = std::abs(totalEnergy(sys()) - E0)/E0;
    const double collisionsPerParticle = 2*contactSteps*dt/tc/n;

    std::cout
        << "    " << n << " spheres, " << collisionsPerParticle
        << " collisions per sphere: energy drift " << drift
        << ", worst deviation " << worst << std::endl;

    EXPECT_GT(collisionsPerParticle, 20);
    EXPECT_LT(drift, 1e-3);
    EXPECT_LT(worst, 1e-3);
}


TEST(Gas, MomentumConservedAndDeterministicWithThreads)
{
    const int threads = omp_get_max_threads();
    omp_set_num_threads(2);

    const std::string dict
    (
        boxDict(2500, 0.4, "type linear; kn 1000; restitution 0.7; mu 0.5;")
    );
    vectorField x[2];
    double dP = 0;
    for (int run = 0; run < 2; ++run)
    {
        demTest::system sys(dict);
        fill(sys, 0.4, 1.0, 3);
        ASSERT_EQ(sys().neighbours().threadStart().size(), 3)
            << "the test needs the two-thread path";

        const dem::particleCloud& c = sys.cloud();
        vector P0(Zero);
        forAll(c.v, i) { P0 += c.mass[i]*c.v[i]; }
        double scale = 0;
        forAll(c.v, i) { scale += c.mass[i]*mag(c.v[i]); }

        double contactSteps = 0;
        for (label k = 0; k < 300; ++k)
        {
            sys().step(sys().deltaT());
            contactSteps += sys().nPairContacts();
        }
        vector P(Zero);
        forAll(c.v, i) { P += c.mass[i]*c.v[i]; }
        dP = mag(P - P0)/scale;
        // Collisions: contact steps over steps per contact
        EXPECT_GT(contactSteps*sys().deltaT()/sys().contactTime(), c.size()/4);

        // In id order
        x[run].setSize(c.size());
        forAll(c.id, i) { x[run][c.id[i]] = c.x[i]; }
    }
    omp_set_num_threads(threads);

    EXPECT_LT(dP, 1e-13) << "momentum change over the sum of |m v|";
    label differ = 0;
    forAll(x[0], i)
    {
        differ += (x[0][i] != x[1][i]);
    }
    EXPECT_EQ(differ, 0) << "two runs with 2 threads must agree bit for bit";
}


TEST(ExternalForce, ImpulseOfAHeldForceIsExact)
{
    // The coupling sets a force per host step and the module sub-cycles:
    // the momentum gained must be the sum of F_k dt_host, exactly, also
    // while the particles collide (contacts cancel in pairs)
    demTest::system sys
    (
        boxDict(40, 0.3, "type linear; kn 1000; restitution 0.7; mu 0.5;")
    );
    fill(sys, 0.3, 0.5, 9);
    dem::particleCloud& c = sys.cloud();
    const label n = c.size();
    const double dt = sys().deltaT();

    vector P0(Zero);
    forAll(c.v, i) { P0 += c.mass[i]*c.v[i]; }

    vector impulse(Zero);
    double scale = 0;
    for (label hostStep = 0; hostStep < 60; ++hostStep)
    {
        // A new force each host step (3 sub-steps), in id order
        vectorField& F = sys().externalForce();
        forAll(F, i)
        {
            const double a = 1e-7*(1 + 0.1*((c.id[i] + hostStep) % 7));
            F[i] = vector(a, -0.5*a, std::sin(0.3*hostStep)*a);
            impulse += 3*dt*F[i];
            scale += 3*dt*mag(F[i]);
        }
        for (int sub = 0; sub < 3; ++sub)
        {
            sys().step(dt);
        }
    }
    vector P(Zero);
    forAll(c.v, i) { P += c.mass[i]*c.v[i]; }
    std::cout << "    " << n << " spheres: |dP - sum F dt| / sum |F| dt = "
        << mag(P - P0 - impulse)/scale << std::endl;
    EXPECT_LT(mag(P - P0 - impulse), 1e-12*scale);
}


// ************************************************************************* //
