/*---------------------------------------------------------------------------*\
  lbmDemFoam: binary head-on collisions against the analytic solutions
  (linear spring-dashpot, unclipped and clipped; Hertz, Chung & Ooi test 1)
\*---------------------------------------------------------------------------*/

#include "demTestTools.H"
#include "contactModel.H"
#include <gtest/gtest.h>
#include <sstream>
#include <cmath>
#include <cstdlib>

using namespace Foam;

namespace
{

const double pi = constant::mathematical::pi;

struct collision
{
    double e;       // measured restitution
    double tc;      // measured (geometric) contact time
    double maxOverlap;
    double maxForce;
    double momentum;    // |m1 v1 + m2 v2| after, relative to before
};


label indexOf(const dem::particleCloud& c, const label id)
{
    forAll(c.id, i)
    {
        if (c.id[i] == id) return i;
    }
    return -1;
}


// Two spheres of diameter D approaching at vRel along x; the first touch
// happens (2 + phase) steps after the start
collision headOn
(
    const std::string& model,
    const double D,
    const double rho,
    const double vRel,
    const double dt,
    const double phase
)
{
    std::ostringstream os;
    os  << "rho " << rho << "; L (" << 10*D << " " << 5*D << " " << 5*D
        << "); periodic (x y z); contactModel { " << model << " }";
    demTest::system sys(os.str());
    dem::particleCloud& c = sys.cloud();
    c.setSize(2);
    c.id = identity(2);
    c.radius = D/2;
    const double gap0 = vRel*dt*(2 + phase);
    c.x[0] = vector(5*D - (D + gap0)/2, 2.5*D, 2.5*D);
    c.x[1] = vector(5*D + (D + gap0)/2, 2.5*D, 2.5*D);
    c.v[0] = vector(vRel/2, 0, 0);
    c.v[1] = vector(-vRel/2, 0, 0);
    sys().initialise();

    collision res{0, 0, 0, 0, 0};
    double t = 0, prevGap = gap0, tStart = -1, tEnd = -1;
    for (label n = 0; n < 100000; ++n)
    {
        sys().step(dt);
        t += dt;
        const dem::particleCloud& cc = sys().cloud();
        const label a = indexOf(cc, 0), b = indexOf(cc, 1);
        const double gap = cc.x[b].x() - cc.x[a].x() - D;
        res.maxOverlap = std::max(res.maxOverlap, -gap);
        res.maxForce = std::max(res.maxForce, mag(cc.f[a]));
        if (prevGap > 0 && gap <= 0)
        {
            tStart = t - dt + dt*prevGap/(prevGap - gap);
        }
        if (tStart > 0 && prevGap <= 0 && gap > 0)
        {
            tEnd = t - dt + dt*(-prevGap)/(gap - prevGap);
        }
        prevGap = gap;
        if (tEnd > 0 && t > tEnd + 3*dt)
        {
            res.e = (cc.v[b].x() - cc.v[a].x())/vRel;
            res.tc = tEnd - tStart;
            res.momentum =
                mag(cc.mass[a]*cc.v[a] + cc.mass[b]*cc.v[b])
               /(cc.mass[a]*vRel/2);
            break;
        }
    }
    return res;
}


std::string linearModel(const double e, const bool clip)
{
    std::ostringstream os;
    os  << "type linear; kn 1000; restitution " << e << "; mu 0;"
        << " clipNormalForce " << (clip ? "yes" : "no") << ";";
    return os.str();
}


// Analytic linear spring-dashpot: contact time and, with the normal force
// clipped at zero, the restitution (the force vanishes at k delta = -c
// delta', after which the spheres fly apart freely)
struct linearTheory
{
    double tc;
    double eClipped;

    linearTheory(const double e, const double meff, const double k)
    {
        const double zeta = dem::dampingRatio(e);
        const double w0 = std::sqrt(k/meff);
        const double beta = zeta*w0;
        const double w = w0*std::sqrt(1 - zeta*zeta);
        tc = pi/w;
        const double wt = pi - std::atan2(2*beta*w, w0*w0 - 2*beta*beta);
        const double ts = wt/w;
        eClipped =
            -std::exp(-beta*ts)*(std::cos(wt) - beta/w*std::sin(wt));
    }
};


const double D = 1e-4, rho = 1165, kn = 1000, vRel = 0.1;
const double meff = demTest::sphereMass(rho, D)/2;

struct errors
{
    double eWorst = 0;      // worst |e - e_theory| over contact phases
    double eMean = 0;       // mean of |e - e_theory|
    double tcWorst = 0;     // worst relative t_c error
    double bound = 0;       // impulse bound 2 zeta w0 dt (1 + e)
};

// Errors over 16 phases of the first touch within a step. The unclipped
// dashpot force jumps at the start and at the end of the contact (c v_n),
// so a fixed step misses up to c v_n dt of impulse at each: the error in e
// is first order in dt, bounded by about 2 zeta w0 dt (1 + e), and depends
// on the phase.
errors phaseErrors(const double e, const bool clip, const double stepsPerTc)
{
    const linearTheory th(e, meff, kn);
    const double eRef = clip ? th.eClipped : e;
    const double dt = th.tc/stepsPerTc;
    const double zeta = dem::dampingRatio(e);

    errors err;
    err.bound = 2*zeta*std::sqrt(kn/meff)*dt*(1 + e);
    const int nPhases = 16;
    for (int p = 0; p < nPhases; ++p)
    {
        const collision c = headOn
        (
            linearModel(e, clip), D, rho, vRel, dt, (p + 0.5)/nPhases
        );
        err.eWorst = std::max(err.eWorst, std::abs(c.e - eRef));
        err.eMean += std::abs(c.e - eRef)/nPhases;
        err.tcWorst = std::max(err.tcWorst, std::abs(c.tc - th.tc)/th.tc);
        EXPECT_LT(c.momentum, 1e-12) << "momentum not conserved";
    }
    return err;
}


void checkConvergence(const double e, const bool clip)
{
    const errors coarse = phaseErrors(e, clip, 50);
    const errors fine = phaseErrors(e, clip, 200);

    std::cout
        << "    e = " << e << (clip ? " clipped" : "") << ": |e error| worst "
        << coarse.eWorst << ", mean " << coarse.eMean << " (dt = t_c/50); "
        << fine.eWorst << ", " << fine.eMean << " (t_c/200); impulse bound "
        << coarse.bound << ", " << fine.bound << "; worst t_c error "
        << coarse.tcWorst << ", " << fine.tcWorst << std::endl;

    EXPECT_LT(coarse.eWorst, coarse.bound) << "e = " << e;
    EXPECT_LT(fine.eWorst, fine.bound) << "e = " << e;
    EXPECT_LT(fine.eMean, 0.5*coarse.eMean)
        << "the e error must fall with dt, e = " << e;
    if (!clip)
    {
        EXPECT_LT(coarse.tcWorst, 0.015) << "e = " << e;
        EXPECT_LT(fine.tcWorst, 0.5*coarse.tcWorst)
            << "the t_c error must fall with dt, e = " << e;
    }
}

} // End anonymous namespace


TEST(BinaryCollision, ClippedTheoryMatchesLiterature)
{
    // Schwager & Poeschel (2007), force-free end of a clipped linear
    // dashpot contact: e = exp(-beta/w (pi - atan(2 beta w/(w^2 - beta^2))))
    for (const double e : {0.1, 0.3, 0.5, 0.9})
    {
        const double zeta = dem::dampingRatio(e);
        const double w = std::sqrt(1 - zeta*zeta);
        const double eSP = std::exp
        (
            -zeta/w*(pi - std::atan(2*zeta*w/(w*w - zeta*zeta)))
        );
        EXPECT_NEAR(linearTheory(e, meff, kn).eClipped, eSP, 1e-12);
    }
    // validation.md (rounded): 0.5 -> 0.55, 0.3 -> 0.39, 0.1 -> 0.24; the
    // closed form gives 0.5503, 0.3971, 0.2527
    EXPECT_NEAR(linearTheory(0.5, meff, kn).eClipped, 0.55, 0.005);
    EXPECT_NEAR(linearTheory(0.3, meff, kn).eClipped, 0.39, 0.01);
    EXPECT_NEAR(linearTheory(0.1, meff, kn).eClipped, 0.24, 0.015);
}


TEST(BinaryCollision, UnclippedRestitutionAndContactTimeConverge)
{
    for (const double e : {0.1, 0.5, 0.9})
    {
        checkConvergence(e, false);
    }
}


TEST(BinaryCollision, ClippedRestitutionConverges)
{
    for (const double e : {0.1, 0.5, 0.9})
    {
        checkConvergence(e, true);
    }

    // Clipping removes the attractive end of the contact: e rises
    const double dt = linearTheory(0.5, meff, kn).tc/200;
    const collision free = headOn(linearModel(0.5, false), D, rho, vRel, dt, 0.3);
    const collision clipped = headOn(linearModel(0.5, true), D, rho, vRel, dt, 0.3);
    EXPECT_GT(clipped.e, free.e + 0.04);
}


TEST(BinaryCollision, HertzChungOoiTest1)
{
    // Chung & Ooi (2011) test 1: glass spheres R = 10 mm, E = 48 GPa,
    // nu = 0.2, rho = 2800, approaching at 2 x 10 m/s, elastic
    const std::string model =
        "type hertzMindlin; E 4.8e10; nu 0.2; restitution 1; mu 0;"
        " impactVelocity 20;";
    const double Dg = 0.02, dt = 40.3e-6/400;
    const collision c = headOn(model, Dg, 2800, 20, dt, 0.5);

    std::cout
        << "    peak overlap " << c.maxOverlap*1e6 << " um (274), peak force "
        << c.maxForce/1e3 << " kN (10.7), contact time " << c.tc*1e6
        << " us (40.3), e " << c.e << std::endl;

    EXPECT_NEAR(c.maxOverlap, 274e-6, 0.01*274e-6);
    EXPECT_NEAR(c.maxForce, 10.7e3, 0.01*10.7e3);
    EXPECT_NEAR(c.tc, 40.3e-6, 0.01*40.3e-6);
    EXPECT_NEAR(c.e, 1, 1e-3);
}


TEST(BinaryCollision, HertzRestitutionIndependentOfSpeed)
{
    // The damping of Tsuji et al. makes e independent of the impact speed;
    // beta(e) is the linear-spring relation, so e is close to, not exactly,
    // the input (Antypov & Elliott 2011)
    const std::string model =
        "type hertzMindlin; E 4.8e10; nu 0.2; restitution 0.6; mu 0;"
        " impactVelocity 5;";
    const double Dg = 0.02;
    const double m = demTest::sphereMass(2800, Dg)/2;
    const double Es = 4.8e10/(2*(1 - 0.04));

    double eSlow = 0, eFast = 0;
    for (const double v : {0.5, 5.0})
    {
        const double tc = 2.87*std::pow(m*m/(0.005*Es*Es*v), 0.2);
        const collision c = headOn(model, Dg, 2800, v, tc/200, 0.5);
        (v < 1 ? eSlow : eFast) = c.e;
    }
    std::cout
        << "    Hertz e at 0.5 m/s " << eSlow << ", at 5 m/s " << eFast
        << " (input 0.6)" << std::endl;
    EXPECT_NEAR(eSlow, eFast, 2e-3);
    EXPECT_NEAR(eSlow, 0.6, 0.05);
}


// ************************************************************************* //
