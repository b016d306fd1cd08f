/*---------------------------------------------------------------------------*\
  lbmDemFoam: unit conversion and the stability guard
\*---------------------------------------------------------------------------*/

#include "latticeUnits.H"
#include "stabilityGuard.H"
#include "IStringStream.H"
#include <gtest/gtest.h>

using namespace Foam;
using namespace Foam::lbm;

namespace
{

dictionary dictFrom(const std::string& text)
{
    IStringStream is(text);
    return dictionary(is);
}

const std::string fluid = "dx 1e-5; rho 1165; mu 0.0206; ";

} // End anonymous namespace


TEST(Units, RoundTrips)
{
    const latticeUnits u(2e-5, 3e-7, 1165, 1.768e-5);
    const vector U(0.1, -0.2, 0.05);
    const vector back = u.toSIVelocity(u.toLatticeVelocity(U));
    for (direction d = 0; d < 3; ++d)
    {
        EXPECT_NEAR(back[d], U[d], 1e-15);
    }
    EXPECT_NEAR(u.toSIVelocity(u.toLatticeVelocity(0.37)), 0.37, 1e-15);

    // nu = cs2 (tau - 1/2) dx^2/dt, both ways
    EXPECT_NEAR(u.deltaTForTau(u.tau()), u.dt(), 1e-20);
    EXPECT_NEAR(u.nuLattice(), (u.tau() - 0.5)/3, 1e-15);
    EXPECT_NEAR(u.nuLattice()*u.dx()*u.dx()/u.dt(), u.nu(), 1e-18);

    // Ma of the speed that deltaTForMa was asked for
    const scalar dt = u.deltaTForMa(0.07, 0.3);
    EXPECT_NEAR(latticeUnits(2e-5, dt, 1165, 1.768e-5).Ma(0.3), 0.07, 1e-14);

    // Stress and force scales: rho (dx/dt)^2 and rho dx^4/dt^2
    EXPECT_NEAR(u.toSIStress(1.0), 1165*sqr(2e-5/3e-7), 1e-9);
    EXPECT_NEAR
    (
        u.toSIForce(vector(1, 0, 0)).x(),
        1165*pow4(2e-5)/sqr(3e-7),
        1e-18
    );
    EXPECT_NEAR(u.toLatticeAcceleration(vector(9.81, 0, 0)).x(), 9.81*sqr(3e-7)/2e-5, 1e-20);
}

TEST(Units, FromDictionaryEachStepKey)
{
    const latticeUnits byTau(dictFrom(fluid + "tau 0.8;"), 0);
    EXPECT_NEAR(byTau.tau(), 0.8, 1e-14);
    EXPECT_EQ(byTau.stepKey(), "tau");
    EXPECT_NEAR(byTau.nu(), 0.0206/1165, 1e-18);

    const latticeUnits byMa(dictFrom(fluid + "Ma 0.05;"), 0.2);
    EXPECT_NEAR(byMa.Ma(0.2), 0.05, 1e-14);

    const latticeUnits byDt(dictFrom(fluid + "deltaT 2e-7;"), 0);
    EXPECT_DOUBLE_EQ(byDt.dt(), 2e-7);

    const latticeUnits byNu(dictFrom("dx 1e-5; rho 1000; nu 1e-6; tau 1;"), 0);
    EXPECT_NEAR(byNu.dt(), (1.0/3.0)*0.5*1e-10/1e-6, 1e-20);
}

TEST(Units, RefusesAmbiguousOrMissingInput)
{
    EXPECT_THROW(latticeUnits(dictFrom(fluid + "tau 0.8; Ma 0.1;"), 1), IOerror);
    EXPECT_THROW(latticeUnits(dictFrom(fluid), 1), IOerror);
    EXPECT_THROW(latticeUnits(dictFrom(fluid + "Ma 0.1;"), 0), IOerror);
    EXPECT_THROW(latticeUnits(dictFrom("dx -1e-5; rho 1; nu 1; tau 1;"), 0), IOerror);
    EXPECT_THROW(latticeUnits(dictFrom("dx 1e-5; rho 0; nu 1; tau 1;"), 0), IOerror);
    EXPECT_THROW(latticeUnits(dictFrom("dx 1e-5; rho 1; nu 1; mu 1; tau 1;"), 0), IOerror);
}

TEST(StabilityGuard, InsideTheEnvelope)
{
    const latticeUnits u(dictFrom(fluid + "tau 0.8;"), 0.1);
    EXPECT_TRUE(stabilityGuard::diagnose(u, 0.1).empty());
    EXPECT_NO_THROW(stabilityGuard::check(u, 0.1, dictFrom(fluid)));
}

TEST(StabilityGuard, TauAtTheLimitIsRefused)
{
    for (const scalar tau : {0.3, 0.5, 0.503})
    {
        const dictionary d(dictFrom(fluid + "tau " + std::to_string(tau) + ";"));
        const latticeUnits u(d, 0.01);
        const string why = stabilityGuard::diagnose(u, 0.01);
        EXPECT_NE(why.find("tau"), std::string::npos) << why;
        EXPECT_NE(why.find("A value that works"), std::string::npos) << why;
        EXPECT_THROW(stabilityGuard::check(u, 0.01, d), IOerror);
    }
    // Just above the limit is accepted
    const latticeUnits ok(dictFrom(fluid + "tau 0.506;"), 0.001);
    EXPECT_TRUE(stabilityGuard::diagnose(ok, 0.001).empty());
}

TEST(StabilityGuard, HighMachIsRefusedWithAWorkingValue)
{
    const latticeUnits u(dictFrom(fluid + "Ma 0.5;"), 0.1);
    const string why = stabilityGuard::diagnose(u, 0.1);
    EXPECT_NE(why.find("Mach"), std::string::npos) << why;

    // The suggested Ma (0.1 here) is inside the envelope
    const latticeUnits fixed(dictFrom(fluid + "Ma 0.1;"), 0.1);
    EXPECT_TRUE(stabilityGuard::diagnose(fixed, 0.1).empty());
}

TEST(StabilityGuard, NoStepWorksAskForAFinerLattice)
{
    // A fast wall and low viscosity: tau > 0.505 needs dt above what
    // Ma <= 0.3 allows at this dx
    const std::string d = "dx 1e-3; rho 1000; nu 1e-6; tau 0.8;";
    const latticeUnits u(dictFrom(d), 10.0);
    const string why = stabilityGuard::diagnose(u, 10.0);
    EXPECT_NE(why.find("Refine the lattice"), std::string::npos) << why;

    // The dx it offers (a quarter of the largest) works with Ma 0.15
    const scalar dxMax =
        stabilityGuard::MaMax*std::sqrt(1.0/3.0)*1e-6
       /(10.0*(1.0/3.0)*(stabilityGuard::tauMin - 0.5));
    const latticeUnits finer
    (
        dictFrom
        (
            "dx " + std::to_string(0.25*dxMax) + "; rho 1000; nu 1e-6; Ma 0.15;"
        ),
        10.0
    );
    EXPECT_TRUE(stabilityGuard::diagnose(finer, 10.0).empty())
        << stabilityGuard::diagnose(finer, 10.0);
}

// ************************************************************************* //
