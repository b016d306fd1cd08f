/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    phi_d from the divergence of the plateau viscosity (viscosityDivergence)
    on synthetic studies with known values: exact points give phi_d and
    the exponent back; over 30 noisy studies the 95 % intervals hold the
    true phi_d and beta_eta; the analysis falls back on it where the
    curvature shows no sign change, or one among insignificant
    curvatures only (9 of 20 noisy Newtonian studies have one), and says
    which estimator it used;
    points that do not diverge, too few points, and a minimum among the
    curves with a yield stress are no estimate.

\*---------------------------------------------------------------------------*/

#include "studyAnalysis.H"
#include "syntheticStudy.H"
#include <gtest/gtest.h>
#include <iostream>

using namespace Foam::suspensionAnalysis;

namespace
{

studySeries seriesOf(const std::vector<flowCurve>& curves, const double etaF)
{
    return studySeries("synthetic", "synthetic", etaF, 0.5, 7.1e-5, curves);
}


//- A Newtonian curve of eta_r at four rates (1 % errors)
flowCurve newtonian(const double phi, const double etaR, const double etaF)
{
    flowCurve c;
    c.phi = phi;
    for (const double g : {10.0, 33.0, 100.0, 330.0})
    {
        c.gammaDot.push_back(g);
        c.etaR.push_back(etaR);
        c.etaRErr.push_back(0.01*etaR);
        c.tau.push_back(etaR*etaF*g);
        c.tauErr.push_back(0.01*c.tau.back());
    }
    return c;
}

} // End anonymous namespace


TEST(ViscosityDivergence, ExactPowerLawIsRecovered)
{
    // 1/eta_r = 0.8 (0.56 - phi)^1.5, Newtonian curves: phi_d to the grid
    // step, the exponent and prefactor to its effect
    const double etaF = 0.0206;
    std::vector<flowCurve> curves;
    for (const double phi : {0.30, 0.40, 0.45, 0.48, 0.50, 0.52})
    {
        const double etaR = 1/(0.8*std::pow(0.56 - phi, 1.5));
        curves.push_back(newtonian(phi, etaR, etaF));
    }
    const studyAnalysis a(seriesOf(curves, etaF));
    const viscosityDivergence& d = a.divergence();
    ASSERT_TRUE(d.found()) << d.note();
    EXPECT_EQ(d.nPoints(), 6);
    EXPECT_NEAR(d.phiD().value, 0.56, 3e-4);
    EXPECT_NEAR(d.beta(), 1.5, 0.02);
    EXPECT_NEAR(d.prefactor(), 0.8, 0.03);
    EXPECT_TRUE(d.phiD().contains(0.56));
    EXPECT_LT(d.phiD().halfWidth(), 0.005);
    EXPECT_FALSE(std::isfinite(d.phiYield()));

    // No sign change of the curvature (all Newtonian): the analysis used
    // the divergence, and says so
    EXPECT_FALSE(a.transition().found());
    ASSERT_TRUE(a.found());
    EXPECT_EQ(a.phiDFrom(), studyAnalysis::phiDMethod::divergence);
    EXPECT_EQ(a.phiD().value, d.phiD().value);

    // Asked for the curvature alone: not found, with the curvature's note
    studyAnalysis::options curvatureOnly;
    curvatureOnly.phiDFrom = studyAnalysis::phiDMethod::curvature;
    const studyAnalysis c(seriesOf(curves, etaF), curvatureOnly);
    EXPECT_FALSE(c.found());
    EXPECT_NE(c.notFound().find("by the curvature: no robust sign change"),
        std::string::npos) << c.notFound();
}


TEST(ViscosityDivergence, SyntheticStudyIsRecovered)
{
    // The synthetic studies of the curvature's test (phi_d in the gap
    // [0.49, 0.52] and off its middle, 10 seeds each), with phi 0.2-0.4
    // added below as in the reduced study (the divergence is not bounded
    // by 0.43-0.49 alone), phi_d from the divergence alone: the 95 %
    // intervals hold the true phi_d and beta_eta in at least 26 of 30,
    // phi_d within 0.005 on average (a sixth of the gap) and its interval
    // narrower than half the gap. (Without the bend in the points'
    // errors the intervals held phi_d in 21 of 30: the lowest rate's
    // 1/eta_r near phi_d holds some shear thinning, 2-5 % at phi 0.47-0.48
    // noise-free, which puts phi_d high by 0.002-0.003.)
    int n = 0, phiDIn = 0, etaIn = 0, tauIn = 0;
    double phiDErr = 0, etaErr = 0, phiDWidth = 0, etaWidth = 0;
    studyAnalysis::options opts;
    opts.phiDFrom = studyAnalysis::phiDMethod::divergence;
    for (const double phiD : {0.505, 0.498, 0.512})
    {
        syntheticStudy::parameters P;
        P.phiD = phiD;
        P.phiBelow.insert(P.phiBelow.begin(), {0.2, 0.3, 0.4});
        for (unsigned seed = 1; seed <= 10; ++seed)
        {
            const studyAnalysis a(seriesOf(P.curves(seed), P.etaF), opts);
            SCOPED_TRACE
            (
                "phi_d " + std::to_string(phiD) + " seed "
              + std::to_string(seed)
            );
            ASSERT_TRUE(a.found()) << a.notFound();
            EXPECT_EQ(a.phiDFrom(), studyAnalysis::phiDMethod::divergence);
            const estimate& pd = a.phiD();
            const auto& eta = a.exponents().eta();
            EXPECT_LE(pd.low, pd.value);
            EXPECT_GE(pd.high, pd.value);
            // The curves above phi_d all have a yield stress: the
            // interval ends below the first of them
            EXPECT_LE(pd.high, a.divergence().phiYield());
            EXPECT_GE(a.divergence().nPoints(), 4);

            ++n;
            phiDIn += pd.contains(phiD);
            etaIn += eta.found && eta.beta.contains(P.betaEta);
            tauIn += a.exponents().tau().found
                && a.exponents().tau().beta.contains(P.betaTau);
            phiDErr += (pd.value - phiD)/30;
            phiDWidth += pd.halfWidth()/30;
            if (eta.found)
            {
                etaErr += (eta.beta.value - P.betaEta)/30;
                etaWidth += eta.beta.halfWidth()/30;
            }
        }
    }
    std::cout
        << "Synthetic studies, phi_d from the divergence: " << n
        << "; true value within the 95 % interval: phi_d " << phiDIn
        << ", beta_eta " << etaIn << ", beta_tau " << tauIn
        << "; mean error: phi_d " << phiDErr << ", beta_eta " << etaErr
        << "; mean half-width: phi_d " << phiDWidth << ", beta_eta "
        << etaWidth << std::endl;
    EXPECT_GE(phiDIn, 26);
    EXPECT_GE(etaIn, 26);
    EXPECT_LT(std::abs(phiDErr), 0.005);
    EXPECT_LT(phiDWidth, 0.015);
    EXPECT_LT(std::abs(etaErr), 0.15);
}


TEST(ViscosityDivergence, AutomaticChoiceOfTheEstimator)
{
    // A sign change of the curvature among significant curves: used
    syntheticStudy::parameters P;
    P.phiBelow.insert(P.phiBelow.begin(), {0.2, 0.3, 0.4});
    const studyAnalysis a(seriesOf(P.curves(1), P.etaF));
    ASSERT_TRUE(a.transition().significant());
    ASSERT_TRUE(a.divergence().found());
    EXPECT_EQ(a.phiDFrom(), studyAnalysis::phiDMethod::curvature);
    EXPECT_EQ(a.phiD().value, a.transition().phiD().value);

    // Newtonian curves of a power law with 2.5 % noise: their curvatures
    // are noise, and where their signs happen to change (among all
    // curves, none significant) the divergence is used instead
    std::mt19937 rng(7);
    std::normal_distribution<double> normal(0, 1);
    int weak = 0;
    for (int study = 0; study < 20; ++study)
    {
        std::vector<flowCurve> curves;
        for (const double phi : {0.1, 0.2, 0.3, 0.4, 0.45, 0.48, 0.5})
        {
            const double etaR = 1/(0.8*std::pow(0.56 - phi, 1.5));
            flowCurve c = newtonian(phi, etaR, P.etaF);
            for (std::size_t i = 0; i < c.size(); ++i)
            {
                const double f = 1 + 0.025*normal(rng);
                c.etaR[i] *= f;
                c.tau[i] *= f;
                c.etaRErr[i] = 0.025*c.etaR[i];
                c.tauErr[i] = 0.025*c.tau[i];
            }
            curves.push_back(c);
        }
        const studyAnalysis b(seriesOf(curves, P.etaF));
        if (b.transition().found() && !b.transition().significant())
        {
            ++weak;
            ASSERT_TRUE(b.divergence().found()) << b.divergence().note();
            EXPECT_EQ(b.phiDFrom(), studyAnalysis::phiDMethod::divergence);
            EXPECT_TRUE(b.phiD().contains(0.56))
                << b.phiD().value << " [" << b.phiD().low << ", "
                << b.phiD().high << "]";
        }
    }
    std::cout << "Noisy Newtonian studies with a sign change among"
        << " insignificant curvatures: " << weak << " of 20" << std::endl;
    EXPECT_GT(weak, 0);
}


TEST(ViscosityDivergence, NoEstimateWithoutADivergence)
{
    const double etaF = 0.0206;

    // Einstein's dilute law, eta_r = 1 + 2.5 phi: nothing diverges below 1
    std::vector<flowCurve> dilute;
    for (const double phi : {0.01, 0.02, 0.03, 0.04, 0.05})
    {
        dilute.push_back(newtonian(phi, 1 + 2.5*phi, etaF));
    }
    const studyAnalysis a(seriesOf(dilute, etaF));
    EXPECT_FALSE(a.divergence().found());
    EXPECT_NE(a.divergence().note().find("do not bound the divergence"),
        std::string::npos) << a.divergence().note();
    EXPECT_FALSE(a.found());
    EXPECT_NE(a.notFound().find("by the divergence"), std::string::npos);

    // Three points: need 4
    dilute.resize(3);
    const studyAnalysis b(seriesOf(dilute, etaF));
    EXPECT_FALSE(b.divergence().found());
    EXPECT_NE(b.divergence().note().find("need 4"), std::string::npos)
        << b.divergence().note();
}


TEST(ViscosityDivergence, YieldStressBoundsPhiD)
{
    // The synthetic study with two curves above phi_d (0.505), both with a
    // yield stress: no point from there on, and phi_d's interval ends
    // there at most
    syntheticStudy::parameters P;
    P.phiBelow.insert(P.phiBelow.begin(), {0.2, 0.3, 0.4});
    P.phiAbove = {0.54, 0.55};
    const studyAnalysis a(seriesOf(P.curves(3), P.etaF));
    ASSERT_TRUE(a.herschelBulkleyFits().back().significantYield());
    ASSERT_TRUE(a.herschelBulkleyFits().end()[-2].significantYield());
    const viscosityDivergence& d = a.divergence();
    EXPECT_EQ(d.phiYield(), 0.54);
    ASSERT_TRUE(d.found()) << d.note();
    EXPECT_LE(d.phiD().high, 0.54);
    for (const criticalExponents::point& p : d.points())
    {
        EXPECT_LT(p.phi, 0.54);
    }
    EXPECT_TRUE(d.phiD().contains(P.phiD))
        << d.phiD().value << " [" << d.phiD().low << ", " << d.phiD().high
        << "]";

    // A yield stress at every phi: no point is left, no estimate
    P.phiBelow.clear();
    P.phiAbove = {0.52, 0.53, 0.54, 0.55, 0.56};
    const studyAnalysis b(seriesOf(P.curves(3), P.etaF));
    EXPECT_FALSE(b.divergence().found());
    EXPECT_NE(b.divergence().note().find("need 4"), std::string::npos)
        << b.divergence().note();
}


// ************************************************************************* //
