/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The collapse quality: small for data that collapse exactly, large for
    wrong exponents or a wrong phi_d; sizes combined through D_p. C_max
    against phi and at phi_d.

\*---------------------------------------------------------------------------*/

#include "scalingCollapse.H"
#include "clusterFraction.H"
#include "syntheticStudy.H"
#include <gtest/gtest.h>

using namespace Foam::suspensionAnalysis;

namespace
{

double quality
(
    const std::vector<flowCurve>& curves,
    const double phiD,
    const double betaEta,
    const double betaTau
)
{
    return scalingCollapse
    (
        curves, scalingCollapse::scaling{phiD, betaEta, betaTau, 1}
    ).quality();
}

} // End anonymous namespace


TEST(ScalingCollapse, ExactCollapseIsTight)
{
    syntheticStudy::parameters P;
    P.noise = 0;
    const std::vector<flowCurve> curves = P.curves(1);
    const scalingCollapse c
    (
        curves, scalingCollapse::scaling{P.phiD, P.betaEta, P.betaTau, 1}
    );
    ASSERT_TRUE(c.found(scalingCollapse::below));
    ASSERT_TRUE(c.found(scalingCollapse::above));
    EXPECT_LT(c.quality(scalingCollapse::below), 0.01);
    EXPECT_LT(c.quality(scalingCollapse::above), 0.04);
    EXPECT_LT(c.quality(), 0.03);
    EXPECT_EQ(c.points().size(), 16u*6u);

    // The master curve below phi_d is f itself
    for (const scalingCollapse::scaledPoint& p : c.points())
    {
        if (p.side == scalingCollapse::below)
        {
            const double f = P.f0*std::pow(1 + std::pow(p.X/P.s0, P.m), P.p);
            EXPECT_NEAR(p.Y, f, 1e-9*f);
            const double Y = c.masterCurve(scalingCollapse::below, p.X);
            EXPECT_NEAR(std::log(Y/f), 0, 0.03);
        }
    }
}


TEST(ScalingCollapse, WrongExponentsScatter)
{
    syntheticStudy::parameters P;
    P.noise = 0;
    const std::vector<flowCurve> curves = P.curves(1);
    const double exact = quality(curves, P.phiD, P.betaEta, P.betaTau);

    const double wrong[] =
    {
        quality(curves, P.phiD, P.betaEta + 0.3, P.betaTau),
        quality(curves, P.phiD, P.betaEta - 0.3, P.betaTau),
        quality(curves, P.phiD, P.betaEta, P.betaTau + 0.3),
        quality(curves, P.phiD, 2.0, 2.0),
        quality(curves, P.phiD + 0.01, P.betaEta, P.betaTau),
        quality(curves, P.phiD + 0.03, P.betaEta, P.betaTau)
    };
    for (const double q : wrong)
    {
        EXPECT_GT(q, 0.1);
        EXPECT_GT(q, 4*exact);
    }

    // With noise the right exponents still collapse better than wrong ones
    P.noise = 0.025;
    const std::vector<flowCurve> noisy = P.curves(2);
    const double right = quality(noisy, P.phiD, P.betaEta, P.betaTau);
    EXPECT_LT(right, quality(noisy, P.phiD, P.betaEta + 0.3, P.betaTau));
    EXPECT_LT(right, quality(noisy, P.phiD + 0.03, P.betaEta, P.betaTau));
}


TEST(ScalingCollapse, SizesCombineThroughDp)
{
    // A second size whose stress and rate scales are twice the first's:
    // the same states at twice tau and gammaDot, same eta_r
    syntheticStudy::parameters P;
    P.noise = 0;
    const std::vector<flowCurve> small = P.curves(1);
    std::vector<flowCurve> large = small;
    for (flowCurve& c : large)
    {
        for (std::size_t i = 0; i < c.size(); ++i)
        {
            c.tau[i] *= 2;
            c.gammaDot[i] *= 2;
        }
    }
    const scalingCollapse::scaling s1{P.phiD, P.betaEta, P.betaTau, 1e-4};
    const scalingCollapse::scaling s2{P.phiD, P.betaEta, P.betaTau, 2e-4};
    const scalingCollapse withDp({small, large}, {s1, s2});
    scalingCollapse::scaling n1 = s1, n2 = s2;
    n1.Dp = n2.Dp = 1;
    const scalingCollapse withoutDp({small, large}, {n1, n2});

    EXPECT_EQ(withDp.points().size(), 2*small.size()*6);
    EXPECT_LT(withDp.quality(), 0.03);
    EXPECT_GT(withoutDp.quality(), 3*withDp.quality());
    EXPECT_EQ(withDp.points().back().set, 1);
}


TEST(ClusterFraction, MeanSpreadAndValueAtPhiD)
{
    // C_max = 2 phi - 0.3 + 0.01 (i - 1) at three rates: mean 2 phi - 0.3,
    // spread 0.01
    std::vector<flowCurve> curves;
    for (const double phi : {0.40, 0.45, 0.50, 0.55})
    {
        flowCurve c;
        c.phi = phi;
        for (int i = 0; i < 3; ++i)
        {
            c.gammaDot.push_back(1 + i);
            c.tau.push_back(1);
            c.tauErr.push_back(0);
            c.etaR.push_back(1);
            c.etaRErr.push_back(0);
            c.Cmax.push_back(2*phi - 0.3 + 0.01*(i - 1));
        }
        curves.push_back(c);
    }
    const clusterFraction cf(curves, estimate{0.48, 0.47, 0.51});
    ASSERT_EQ(cf.points().size(), 4u);
    EXPECT_NEAR(cf.points()[1].mean, 0.6, 1e-12);
    EXPECT_NEAR(cf.points()[1].spread, 0.01, 1e-12);
    ASSERT_TRUE(cf.found());
    EXPECT_NEAR(cf.atPhiD().value, 0.66, 1e-12);
    EXPECT_NEAR(cf.atPhiD().low, 0.64, 1e-12);
    EXPECT_NEAR(cf.atPhiD().high, 0.72, 1e-12);

    // phi_d outside the phi measured: no value
    EXPECT_FALSE(clusterFraction(curves, estimate{0.6, 0.58, 0.62}).found());
}


// ************************************************************************* //
