/*---------------------------------------------------------------------------*\
  lbmDemFoam: oblique impact of a sphere on a wall with friction, against the
  rigid-body impulse solution (sliding and sticking/rolling regimes)
\*---------------------------------------------------------------------------*/

#include "demTestTools.H"
#include <gtest/gtest.h>
#include <sstream>
#include <cmath>

using namespace Foam;

namespace
{

const double D = 1e-4, R = D/2, rho = 1165, kn = 1000;

struct rebound
{
    double vt;      // tangential velocity after (m/s)
    double omegaR;  // omega_y R after (m/s)
    double vn;      // normal velocity after (m/s, > 0 away from the wall)
};


// Sphere hitting the bottom wall at (vt, 0, -vn), no spin
rebound impact
(
    const double vt,
    const double vn,
    const std::string& model,
    const double stepsPerTc
)
{
    std::ostringstream os;
    os  << "rho " << rho << "; L (" << 10*D << " " << 10*D << " " << 10*D
        << "); periodic (x y); walls { bottom { face zMin; }"
        << " top { face zMax; } } contactModel { " << model << " }";
    demTest::system sys(os.str());
    dem::particleCloud& c = sys.cloud();
    c.setSize(1);
    c.id = identity(1);
    c.radius = R;
    c.x[0] = vector(5*D, 5*D, 5*D);
    sys().initialise();

    const double dt = sys().contactTime()/stepsPerTc;
    c.x[0] = vector(5*D, 5*D, R + 2.3*vn*dt);
    c.v[0] = vector(vt, 0, -vn);
    sys().refresh();

    bool touched = false;
    for (label n = 0; n < 100000; ++n)
    {
        sys().step(dt);
        const double gap = sys().cloud().x[0].z() - R;
        touched = touched || gap < 0;
        if (touched && gap > 0)
        {
            sys().step(dt);
            break;
        }
    }
    const dem::particleCloud& cc = sys().cloud();
    return {cc.v[0].x(), cc.omega[0].y()*R, cc.v[0].z()};
}


std::string model(const double e, const double mu, const bool clip)
{
    std::ostringstream os;
    // Tangential damping gamma_t = 2/7 c_n: the tangential oscillator of a
    // sticking contact (mass 2/7 m) then has the normal one's damping ratio
    os  << "type linear; kn " << kn << "; kt " << 2*kn/7 << "; restitution "
        << e << "; tangentialDamping " << 2.0/7.0 << "; mu " << mu
        << "; clipNormalForce " << (clip ? "yes" : "no") << ";";
    return os.str();
}

} // End anonymous namespace


TEST(ObliqueImpact, SlidingRegime)
{
    // Gross sliding throughout: the tangential impulse is mu J_n, with
    // J_n = m (1 + e_n) v_n (clipped normal force, so that |F_n| = F_n):
    //   vt' = vt - mu (1 + e_n) vn,  omega' R = 5/2 mu (1 + e_n) vn
    const double mu = 0.3, vn = 0.1, vt = 0.5;
    for (const double e : {0.5, 0.9})
    {
        const rebound r = impact(vt, vn, model(e, mu, true), 200);
        const double en = r.vn/vn;
        const double J = mu*(1 + en)*vn;

        std::cout
            << "    sliding e = " << e << ": vt' " << r.vt << " (theory "
            << vt - J << "), omega R " << r.omegaR << " (" << 2.5*J << ")"
            << std::endl;

        ASSERT_GT(vt - J - 2.5*J, 0) << "the set-up must slide throughout";
        EXPECT_NEAR(r.vt, vt - J, 1e-3*vt);
        EXPECT_NEAR(r.omegaR, 2.5*J, 1e-3*vt);
    }
}


TEST(ObliqueImpact, StickingRegime)
{
    // vt/vn < 7/2 mu: with kt = 2/7 kn and gamma_t = 2/7 c_n the tangential
    // force stays (2/7)(vt/vn) F_n, never reaches the cap, and the contact
    // point rebounds with -e times its velocity:
    //   vt' = vt (1 - 2/7 (1 + e)),  omega' R = 5/7 (1 + e) vt
    const double mu = 0.5, vn = 0.1, vt = 0.08;
    for (const double e : {0.5, 0.9})
    {
        double err[2] = {0, 0};
        int k = 0;
        for (const double steps : {50.0, 200.0})
        {
            const rebound r = impact(vt, vn, model(e, mu, false), steps);
            const double vtTh = vt*(1 - 2.0/7.0*(1 + e));
            const double wTh = 5.0/7.0*(1 + e)*vt;

            std::cout
                << "    sticking e = " << e << ", dt = t_c/" << steps
                << ": vt' " << r.vt << " (theory " << vtTh << "), omega R "
                << r.omegaR << " (" << wTh << ")" << std::endl;

            err[k++] = std::max
            (
                std::abs(r.vt - vtTh), std::abs(r.omegaR - wTh)
            )/vt;
        }
        EXPECT_LT(err[0], 0.03) << "e = " << e;
        EXPECT_LT(err[1], 0.01) << "e = " << e;
        EXPECT_LT(err[1], 0.5*err[0]) << "error must fall with dt, e = " << e;
    }
}


TEST(ObliqueImpact, FrictionlessKeepsTangentialVelocity)
{
    const rebound r = impact(0.3, 0.1, model(0.7, 0, false), 50);
    EXPECT_DOUBLE_EQ(r.vt, 0.3);
    EXPECT_DOUBLE_EQ(r.omegaR, 0);
}

TEST(RollingResistance, RollingSphereDeceleratesAtFiveSeventhsMuRG)
{
    // A sphere rolling without slip on a plate under gravity g, with the
    // rolling-resistance torque mu_r R N (N = m g): a = -5/7 mu_r g. Without
    // it the sphere keeps rolling.
    auto roll = [](const double muR, double& aMeasured, double& slip)
    {
        const double g = 1000;
        std::ostringstream os;
        os  << "rho " << rho << "; L (" << 10*D << " " << 10*D << " " << 10*D
            << "); periodic (x y); walls { bottom { face zMin; }"
            << " top { face zMax; } } gravity (0 0 " << -g << ");"
            << " contactModel { type linear; kn " << kn << "; restitution 0.3;"
            << " mu 0.5; rollingFriction " << muR << "; }";
        demTest::system sys(os.str());
        dem::particleCloud& c = sys.cloud();
        c.setSize(1);
        c.id = identity(1);
        c.radius = R;
        const double m = demTest::sphereMass(rho, D);
        const double v0 = 0.005;
        c.x[0] = vector(5*D, 5*D, R - m*g/kn);     // resting overlap
        c.v[0] = vector(v0, 0, 0);
        c.omega[0] = vector(0, v0/R, 0);
        sys().initialise();

        const double dt = sys().deltaT();
        const label n = label(2e-5/dt);
        for (label k = 0; k < n; ++k)
        {
            sys().step(dt);
        }
        const dem::particleCloud& cc = sys().cloud();
        aMeasured = (cc.v[0].x() - v0)/(n*dt);
        slip = std::abs(cc.v[0].x() - cc.omega[0].y()*R)/v0;
    };

    double a0, s0, a1, s1;
    roll(0, a0, s0);
    roll(0.05, a1, s1);
    const double aTheory = -5.0/7.0*0.05*1000;
    std::cout << "    deceleration without " << a0 << ", with mu_r 0.05 "
        << a1 << " m/s^2 (theory " << aTheory << "); slip " << s0 << ", "
        << s1 << std::endl;
    EXPECT_LT(std::abs(a0), 1e-3*std::abs(aTheory));
    EXPECT_NEAR(a1, aTheory, 0.02*std::abs(aTheory));
    EXPECT_LT(s1, 1e-3) << "the sphere must roll, not slide";
}


// ************************************************************************* //
