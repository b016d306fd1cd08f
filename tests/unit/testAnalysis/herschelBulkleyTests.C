/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Herschel-Bulkley fits of synthetic flow curves with known tau_y, K, n
    over 2 decades of shear rate, 2-5 % multiplicative noise, fixed seeds:
    the true values lie within the intervals, the intervals are not
    uselessly wide, the ill-conditioned cases fall back to a fixed n and
    say so, and tau_y = 0 data give a tau_y consistent with 0.

\*---------------------------------------------------------------------------*/

#include "herschelBulkley.H"
#include "syntheticStudy.H"
#include <gtest/gtest.h>
#include <iostream>
#include <stdexcept>

using namespace Foam::suspensionAnalysis;

namespace
{

struct law
{
    double tauY, K, n, noise;
};

//- Stresses of the law at the rates, with noise; errors at the noise level
void sample
(
    const law& l,
    const std::vector<double>& g,
    const unsigned seed,
    std::vector<double>& tau,
    std::vector<double>& err
)
{
    std::mt19937 rng(seed);
    std::normal_distribution<double> normal(0, 1);
    tau.clear();
    err.clear();
    for (const double x : g)
    {
        const double t =
            (l.tauY + l.K*std::pow(x, l.n))*(1 + l.noise*normal(rng));
        tau.push_back(t);
        err.push_back(l.noise*t);
    }
}

const std::vector<law> laws
{
    {10, 2, 0.6, 0.02},
    {10, 5, 0.5, 0.05},
    {2, 5, 0.5, 0.03},
    {5, 1, 1.2, 0.03}
};

} // End anonymous namespace


TEST(HerschelBulkley, ExactDataAreRecovered)
{
    const std::vector<double> g = syntheticStudy::logSpaced(0.1, 10, 6);
    for (const law& l : laws)
    {
        std::vector<double> tau, err;
        sample(law{l.tauY, l.K, l.n, 0}, g, 1, tau, err);
        const herschelBulkley hb(g, tau, err);
        EXPECT_FALSE(hb.fixedN());
        EXPECT_NEAR(hb.n().value, l.n, 1e-3);
        EXPECT_NEAR(hb.tauY().value, l.tauY, 1e-3*l.tauY);
        EXPECT_NEAR(hb.K().value, l.K, 1e-3*l.K);
        EXPECT_NEAR(hb(3), l.tauY + l.K*std::pow(3, l.n), 1e-6*hb(3));
    }
}


TEST(HerschelBulkley, TrueValuesWithinIntervals)
{
    // 4 laws x 6 seeds. Intervals of two standard errors (deltaChi2 = 4,
    // about 95 %) hold the true values in all but at most one fit per
    // parameter; those of one standard error (the default) in more than
    // half of them for n (68 % expected) but not in all of them for all
    // three parameters: they are not wide for safety
    const std::vector<double> g = syntheticStudy::logSpaced(0.1, 10, 6);
    herschelBulkley::options two;
    two.deltaChi2 = 4;
    int fits = 0, nIn = 0, tauYIn = 0, KIn = 0, nIn1 = 0, allIn1 = 0;
    for (const law& l : laws)
    {
        for (unsigned seed = 1; seed <= 6; ++seed)
        {
            std::vector<double> tau, err;
            sample(l, g, seed, tau, err);
            const herschelBulkley hb(g, tau, err, two);
            SCOPED_TRACE
            (
                "law tau_y " + std::to_string(l.tauY) + " n "
              + std::to_string(l.n) + " seed " + std::to_string(seed)
            );
            EXPECT_FALSE(hb.fixedN()) << hb.note();
            ++fits;
            nIn += hb.n().contains(l.n);
            tauYIn += hb.tauY().contains(l.tauY);
            KIn += hb.K().contains(l.K);

            // Not uselessly wide: n to within +-0.3, tau_y within [0, 2 tau_y]
            EXPECT_LT(hb.n().halfWidth(), 0.3);
            EXPECT_LT(hb.tauY().halfWidth(), l.tauY);

            const herschelBulkley one(g, tau, err);
            nIn1 += one.n().contains(l.n);
            allIn1 +=
                one.n().contains(l.n) && one.tauY().contains(l.tauY)
             && one.K().contains(l.K);
            EXPECT_LT(one.n().halfWidth(), hb.n().halfWidth());
        }
    }
    std::cout
        << "Herschel-Bulkley, " << fits << " fits, true value within two"
        << " standard errors: n " << nIn << ", tau_y " << tauYIn << ", K "
        << KIn << "; n within one: " << nIn1 << std::endl;
    EXPECT_GE(nIn, fits - 1);
    EXPECT_GE(tauYIn, fits - 1);
    EXPECT_GE(KIn, fits - 1);
    EXPECT_GT(nIn1, fits/2);
    EXPECT_LT(allIn1, fits);
}


TEST(HerschelBulkley, FewRatesFallBackToFixedN)
{
    const std::vector<double> g{1, 10, 100};
    std::vector<double> tau, err;
    sample(law{10, 2, 0.6, 0.02}, g, 3, tau, err);

    const herschelBulkley hb(g, tau, err);
    EXPECT_TRUE(hb.fixedN());
    EXPECT_DOUBLE_EQ(hb.n().value, 1);
    EXPECT_NE(hb.note().find("3 distinct shear rates"), std::string::npos)
        << hb.note();

    herschelBulkley::options half;
    half.fixedN = 0.5;
    const herschelBulkley hb2(g, tau, err, half);
    EXPECT_TRUE(hb2.fixedN());
    EXPECT_DOUBLE_EQ(hb2.n().value, 0.5);
    EXPECT_DOUBLE_EQ(hb2.n().low, 0.5);

    // Repeats of a rate are not distinct rates
    const std::vector<double> g4{1, 1, 10, 100};
    sample(law{10, 2, 0.6, 0.02}, g4, 3, tau, err);
    EXPECT_TRUE(herschelBulkley(g4, tau, err).fixedN());

    // One rate: no fit at all
    const herschelBulkley none({5, 5}, {1, 1.1}, {0.1, 0.1});
    EXPECT_FALSE(none.valid());
    EXPECT_FALSE(none.significantYield());
}


TEST(HerschelBulkley, UndeterminedNFallsBack)
{
    // The rate-dependent part is buried in the noise: any n fits
    const std::vector<double> g = syntheticStudy::logSpaced(0.1, 10, 6);
    std::vector<double> tau, err;
    sample(law{10, 0.002, 0.5, 0.03}, g, 5, tau, err);

    const herschelBulkley hb(g, tau, err);
    EXPECT_TRUE(hb.fixedN());
    EXPECT_DOUBLE_EQ(hb.n().value, 1);
    EXPECT_NE(hb.note().find("whole grid"), std::string::npos) << hb.note();
    EXPECT_TRUE(hb.tauY().contains(10));
}


TEST(HerschelBulkley, ZeroYieldStressIsConsistentWithZero)
{
    const std::vector<double> g = syntheticStudy::logSpaced(1, 100, 6);
    herschelBulkley::options two;
    two.deltaChi2 = 4;
    for (unsigned seed = 1; seed <= 6; ++seed)
    {
        std::vector<double> tau, err;
        sample(law{0, 5, 0.5, 0.03}, g, seed, tau, err);
        const herschelBulkley hb(g, tau, err, two);
        SCOPED_TRACE("seed " + std::to_string(seed));
        EXPECT_GE(hb.tauY().value, 0);
        EXPECT_DOUBLE_EQ(hb.tauY().low, 0);
        EXPECT_FALSE(hb.significantYield());
        EXPECT_TRUE(hb.n().contains(0.5));
    }

    // The same flow with a yield stress of 10 Pa: significant
    std::vector<double> tau, err;
    sample(law{10, 5, 0.5, 0.03}, g, 1, tau, err);
    EXPECT_TRUE(herschelBulkley(g, tau, err).significantYield());
}


TEST(HerschelBulkley, BadInputIsRefused)
{
    EXPECT_THROW
    (
        herschelBulkley({1, 2}, {1}, {0.1, 0.1}),
        std::invalid_argument
    );
    EXPECT_THROW
    (
        herschelBulkley({1, 2, 3, 4}, {1, -1, 2, 3}, {0.1, 0.1, 0.1, 0.1}),
        std::invalid_argument
    );
    EXPECT_THROW
    (
        herschelBulkley({0, 2, 3, 4}, {1, 1, 2, 3}, {0.1, 0.1, 0.1, 0.1}),
        std::invalid_argument
    );
}


// ************************************************************************* //
