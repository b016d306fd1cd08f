/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    phi_d, beta_eta and beta_tau from full synthetic studies (7 phi below
    phi_d, 9 above, 6 shear rates over 2 decades, 2.5 % noise) with known
    values: the true values lie within the 95 % intervals for several
    seeds and positions of phi_d between the measured phi; a phi_d 0.03
    off is not accepted, and exponents measured about it miss the true
    ones; the sign convention of the curvature; no sign change is
    reported as such.

\*---------------------------------------------------------------------------*/

#include "studyAnalysis.H"
#include "syntheticStudy.H"
#include <gtest/gtest.h>
#include <iostream>

using namespace Foam::suspensionAnalysis;

namespace
{

studySeries seriesOf(const syntheticStudy::parameters& P, const unsigned seed)
{
    return studySeries
    (
        "synthetic", "synthetic", P.etaF, 0.5, 7.1e-5, P.curves(seed)
    );
}

} // End anonymous namespace


TEST(JammingTransition, CurvatureSignConvention)
{
    // Noise-free: flat then rising below phi_d (c > 0), plunging towards
    // the yield stress above it (c < 0)
    syntheticStudy::parameters P;
    P.noise = 0;
    std::mt19937 rng(1);
    for (const double phi : P.phiBelow)
    {
        const auto k = jammingTransition::fitCurvature(P.curve(phi, rng));
        ASSERT_TRUE(k.valid);
        EXPECT_GT(k.c, 0) << "phi " << phi;
        EXPECT_GT(k.bend(), 0);
    }
    for (const double phi : P.phiAbove)
    {
        const auto k = jammingTransition::fitCurvature(P.curve(phi, rng));
        EXPECT_LT(k.c, 0) << "phi " << phi;
    }

    // y = a + b x + c x^2 exactly: the coefficients come back
    flowCurve q;
    for (const double x : {0.0, 0.5, 1.0, 2.0, 3.0})
    {
        q.tau.push_back(std::exp(x));
        q.etaR.push_back(std::exp(-(0.3 - 0.2*x + 0.1*x*x)));
        q.etaRErr.push_back(0.01*q.etaR.back());
        q.gammaDot.push_back(q.tau.back()*q.etaR.back());
        q.tauErr.push_back(0);
    }
    const auto k = jammingTransition::fitCurvature(q);
    EXPECT_NEAR(k.a, 0.3, 1e-9);
    EXPECT_NEAR(k.b, -0.2, 1e-9);
    EXPECT_NEAR(k.c, 0.1, 1e-9);
    EXPECT_NEAR(k.slopeLow, -0.2, 1e-9);
}


TEST(JammingTransition, NoSignChangeIsReported)
{
    syntheticStudy::parameters P;
    P.phiAbove.clear();
    const jammingTransition t(P.curves(1));
    EXPECT_FALSE(t.found());
    EXPECT_NE(t.note().find("no robust sign change"), std::string::npos)
        << t.note();

    // Asked for the curvature alone, the analysis finds no phi_d (by
    // default it falls back on the divergence: divergenceTests.C)
    studyAnalysis::options curvatureOnly;
    curvatureOnly.phiDFrom = studyAnalysis::phiDMethod::curvature;
    const studyAnalysis a(seriesOf(P, 1), curvatureOnly);
    EXPECT_FALSE(a.found());
    EXPECT_FALSE(a.collapsed());
}


TEST(CriticalExponents, SyntheticStudyIsRecovered)
{
    // phi_d in the middle of the gap [0.49, 0.52] between measured phi
    // and off it, 10 seeds each. Per study: phi_d found between the phi
    // that bracket it, its interval at most +-0.02. Over the 30: the 95 %
    // intervals hold the true values in at least 26 (about 28.5 expected;
    // a phi_d 0.005 off the truth, or intervals half as wide, fall well
    // below), the estimates are not biased, and the intervals are narrow
    // enough on average to mean something
    int n = 0, phiDIn = 0, etaIn = 0, tauIn = 0;
    double phiDErr = 0, etaErr = 0, tauErr = 0;
    double phiDWidth = 0, etaWidth = 0, tauWidth = 0;
    for (const double phiD : {0.505, 0.498, 0.512})
    {
        syntheticStudy::parameters P;
        P.phiD = phiD;
        for (unsigned seed = 1; seed <= 10; ++seed)
        {
            const studyAnalysis a(seriesOf(P, seed));
            SCOPED_TRACE
            (
                "phi_d " + std::to_string(phiD) + " seed "
              + std::to_string(seed)
            );
            ASSERT_TRUE(a.found()) << a.transition().note();
            ASSERT_TRUE(a.collapsed());
            const jammingTransition& t = a.transition();
            const estimate& pd = t.phiD();
            const auto& eta = a.exponents().eta();
            const auto& tau = a.exponents().tau();

            EXPECT_TRUE(t.positiveBelow());
            EXPECT_LT(t.phiBefore(), phiD);
            EXPECT_GT(t.phiAfter(), phiD);
            EXPECT_LE(pd.low, pd.value);
            EXPECT_GE(pd.high, pd.value);
            EXPECT_LE(pd.halfWidth(), 0.02);
            EXPECT_GE(eta.nPoints, 4);
            EXPECT_GE(tau.nPoints, 5);

            // The interval of phi_d widens those of the exponents
            EXPECT_LE(eta.beta.low, eta.betaFit.low);
            EXPECT_GE(tau.beta.high, tau.betaFit.high);

            ++n;
            phiDIn += pd.contains(phiD);
            etaIn += eta.beta.contains(P.betaEta);
            tauIn += tau.beta.contains(P.betaTau);
            phiDWidth += pd.halfWidth()/30;
            etaWidth += eta.beta.halfWidth()/30;
            tauWidth += tau.beta.halfWidth()/30;
            phiDErr += (pd.value - phiD)/30;
            etaErr += (eta.beta.value - P.betaEta)/30;
            tauErr += (tau.beta.value - P.betaTau)/30;
        }
    }
    std::cout
        << "Synthetic studies: " << n << "; true value within the 95 %"
        << " interval: phi_d " << phiDIn << ", beta_eta " << etaIn
        << ", beta_tau " << tauIn << "; mean error: phi_d " << phiDErr
        << ", beta_eta " << etaErr << ", beta_tau " << tauErr
        << "; mean half-width: phi_d " << phiDWidth << ", beta_eta "
        << etaWidth << ", beta_tau " << tauWidth << std::endl;
    EXPECT_GE(phiDIn, 26);
    EXPECT_GE(etaIn, 26);
    EXPECT_GE(tauIn, 26);
    EXPECT_LT(std::abs(phiDErr), 0.002);
    EXPECT_LT(std::abs(etaErr), 0.15);
    EXPECT_LT(std::abs(tauErr), 0.15);
    EXPECT_LT(phiDWidth, 0.01);
    EXPECT_LT(etaWidth, 0.4);
    EXPECT_LT(tauWidth, 0.5);
}


TEST(CriticalExponents, WrongPhiDIsNotAccepted)
{
    syntheticStudy::parameters P;
    for (unsigned seed = 1; seed <= 4; ++seed)
    {
        const studyAnalysis a(seriesOf(P, seed));
        ASSERT_TRUE(a.found());
        const estimate& pd = a.transition().phiD();
        SCOPED_TRACE("seed " + std::to_string(seed));

        // The estimate does not accept a phi_d 0.03 off
        EXPECT_FALSE(pd.contains(P.phiD + 0.03));
        EXPECT_FALSE(pd.contains(P.phiD - 0.03));

        // Exponents measured about phi_d + 0.03 (its interval as wide as
        // the estimate's) miss the true exponents
        const double shift = 0.03;
        const estimate wrong{pd.value + shift, pd.low + shift, pd.high + shift};
        const auto& curves = a.series().curves();
        const criticalExponents e
        (
            criticalExponents::lowStressPoints
            (
                curves, a.transition().curvatures(), wrong.value
            ),
            criticalExponents::yieldStressPoints
            (
                curves, a.herschelBulkleyFits(), wrong.value
            ),
            wrong
        );
        ASSERT_TRUE(e.eta().found);
        ASSERT_TRUE(e.tau().found);
        EXPECT_FALSE(e.eta().beta.contains(P.betaEta))
            << e.eta().beta.value << " [" << e.eta().beta.low << ", "
            << e.eta().beta.high << "]";
        EXPECT_FALSE(e.tau().beta.contains(P.betaTau))
            << e.tau().beta.value << " [" << e.tau().beta.low << ", "
            << e.tau().beta.high << "]";
    }
}


TEST(CriticalExponents, PowerLawOfExactPoints)
{
    // value = 3 (phi_d - phi)^1.5 exactly: the line through the points
    std::vector<criticalExponents::point> below;
    for (const double phi : {0.40, 0.42, 0.44, 0.46, 0.48})
    {
        criticalExponents::point p;
        p.phi = phi;
        p.value = 3*std::pow(0.5 - phi, 1.5);
        p.lnErr = 0.02;
        p.used = true;
        below.push_back(p);
    }
    below.back().used = false;
    below.back().value *= 10;
    double beta = 0, h = 0, C = 0;
    int n = 0;
    ASSERT_TRUE(criticalExponents::fitLine(below, 0.5, -1, beta, h, C, n));
    EXPECT_EQ(n, 4);
    EXPECT_NEAR(beta, 1.5, 1e-9);
    EXPECT_NEAR(C, 3, 1e-9);

    // Fewer than 2 points: no fit, and the reason
    const criticalExponents e(below, {}, estimate{0.5, 0.49, 0.51});
    EXPECT_TRUE(e.eta().found);
    EXPECT_FALSE(e.tau().found);
    EXPECT_NE(e.tau().note.find("above"), std::string::npos);
    // phi_d's interval makes that of beta wider than the fit's own
    EXPECT_LT(e.eta().beta.low, 1.5 - 1e-3);
    EXPECT_GT(e.eta().beta.high, 1.5 + 1e-3);
}


// ************************************************************************* //
