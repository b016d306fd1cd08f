/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The results table: columns by name, tolerance of extra columns and of
    anything in rows that are not ok, errors that name the file, the line
    and the column; the split of a group into series by parameter set;
    the packings of a point averaged.

\*---------------------------------------------------------------------------*/

#include "resultsTable.H"
#include "studySeries.H"
#include <gtest/gtest.h>
#include <cmath>
#include <sstream>
#include <stdexcept>

using namespace Foam::suspensionAnalysis;

namespace
{

//- The message of the runtime_error that f throws ("" if none)
template<class F>
std::string errorOf(F f)
{
    try
    {
        f();
    }
    catch (const std::runtime_error& e)
    {
        return e.what();
    }
    return "";
}


const char* study =
    "# results of a sweep\n"
    "# group point phi gammaDot Dmax mu muP eta_r eta_r_err tau tau_err"
    " C_max extra status\n"
    "base 1 0.30 100 7.1e-5 0.0206 0.5 3.1 0.05 6.39 0.10 0.40 a ok\n"
    "base 2 0.30 300 7.1e-5 0.0206 0.5 3.0 0.05 18.5 0.30 0.50 b ok\n"
    "base 3 0.40 100 7.1e-5 0.0206 0.5 nan nan  nan  nan  nan  c diverged\n"
    "\n"
    "base 4 0.40 300 7.1e-5 0.0206 0.5 7.0 0.10 43.3 0.60 0.70 d ok # note\n"
    "base 5 0.40 100 7.1e-5 0.0206 0.5 7.5 0.10 15.4 0.20 0.60 e ok\n"
    "visc 1 0.30 100 7.1e-5 0.00206 0.5 3.2 0.05 0.66 0.01 0.30 f ok\n"
    "visc 2 0.30 100 7.1e-5 0.206 0.5 2.9 0.05 59.7 0.90 0.45 g ok\n";

} // End anonymous namespace


TEST(ResultsTable, ColumnsByName)
{
    std::istringstream is(study);
    const resultsTable t(is, "results.dat");

    EXPECT_EQ(t.columns().size(), 14u);
    EXPECT_EQ(t.column("group"), 0u);
    EXPECT_EQ(t.column("status"), 13u);
    EXPECT_TRUE(t.found("extra"));
    EXPECT_FALSE(t.found("Z"));
    ASSERT_EQ(t.size(), 7u);
    EXPECT_EQ(t.line(0), 3u);
    EXPECT_EQ(t.line(3), 7u);
    EXPECT_EQ(t.text(2, "status"), "diverged");
    EXPECT_DOUBLE_EQ(t.value(1, "tau"), 18.5);
    EXPECT_DOUBLE_EQ(t.value(0, "Dmax"), 7.1e-5);
    EXPECT_EQ(t.text(3, "extra"), "d");
}


TEST(ResultsTable, MissingColumnNamesFileAndColumn)
{
    std::istringstream is(study);
    const resultsTable t(is, "results.dat");

    const std::string msg = errorOf([&]() { t.column("steady"); });
    EXPECT_NE(msg.find("results.dat"), std::string::npos) << msg;
    EXPECT_NE(msg.find("'steady'"), std::string::npos) << msg;

    const std::string req =
        errorOf([&]() { t.require({"phi", "Re_p", "kappa"}); });
    EXPECT_NE(req.find("'Re_p', 'kappa'"), std::string::npos) << req;
    EXPECT_EQ(req.find("'phi'"), std::string::npos) << req;
}


TEST(ResultsTable, BadCellNamesFileLineAndColumn)
{
    std::istringstream is(study);
    const resultsTable t(is, "results.dat");

    const std::string msg = errorOf([&]() { t.value(2, "tau"); });
    EXPECT_NE(msg.find("results.dat:5"), std::string::npos) << msg;
    EXPECT_NE(msg.find("'tau'"), std::string::npos) << msg;
    EXPECT_NE(msg.find("'nan'"), std::string::npos) << msg;

    EXPECT_NE(errorOf([&]() { t.value(0, "extra"); }), "");
}


TEST(ResultsTable, MalformedTablesAreRefused)
{
    std::istringstream fields("# a b c\n1 2 3\n1 2\n");
    const std::string msg =
        errorOf([&]() { resultsTable(fields, "short.dat"); });
    EXPECT_NE(msg.find("short.dat:3"), std::string::npos) << msg;

    std::istringstream noHeader("1 2 3\n");
    EXPECT_NE(errorOf([&]() { resultsTable(noHeader, "x.dat"); }), "");

    std::istringstream twice("# a b a\n1 2 3\n");
    EXPECT_NE(errorOf([&]() { resultsTable(twice, "x.dat"); }).find("'a'"),
        std::string::npos);

    EXPECT_NE
    (
        errorOf([]() { resultsTable("/nonexistent/results.dat"); })
            .find("/nonexistent/results.dat"),
        std::string::npos
    );
}


TEST(StudySeries, GroupsSplitByParameterSet)
{
    std::istringstream is(study);
    const resultsTable t(is, "results.dat");

    const std::vector<std::string> groups = studySeries::groups(t);
    ASSERT_EQ(groups.size(), 2u);
    EXPECT_EQ(groups[0], "base");
    EXPECT_EQ(groups[1], "visc");

    // Rows not ok are skipped, whatever their numeric columns hold
    const std::vector<studySeries> base = studySeries::read(t, "base");
    ASSERT_EQ(base.size(), 1u);
    EXPECT_EQ(base[0].name(), "base");
    EXPECT_EQ(base[0].skipped(), 1u);
    EXPECT_EQ(base[0].nPoints(), 4u);
    ASSERT_EQ(base[0].curves().size(), 2u);
    const flowCurve& c = base[0].curves()[1];
    EXPECT_DOUBLE_EQ(c.phi, 0.40);
    // Sorted by shear rate
    EXPECT_DOUBLE_EQ(c.gammaDot[0], 100);
    EXPECT_DOUBLE_EQ(c.tau[0], 15.4);
    EXPECT_DOUBLE_EQ(c.Cmax[1], 0.70);
    EXPECT_DOUBLE_EQ(base[0].etaF(), 0.0206);
    EXPECT_DOUBLE_EQ(base[0].Dp(), 7.1e-5);

    // Two fluid viscosities: two series named after eta_f
    const std::vector<studySeries> visc = studySeries::read(t, "visc");
    ASSERT_EQ(visc.size(), 2u);
    EXPECT_EQ(visc[0].name(), "visc-eta_f0.00206");
    EXPECT_EQ(visc[1].name(), "visc-eta_f0.206");

    EXPECT_NE(errorOf([&]() { studySeries::read(t, "none"); }).find("'none'"),
        std::string::npos);
}


TEST(StudySeries, PackingsOfAPointAreAveraged)
{
    std::istringstream is
    (
        "# group phi gammaDot Dmax mu muP seed eta_r eta_r_err tau tau_err"
        " C_max status\n"
        "base 0.58 100 7e-5 0.02 0.5 1 10 0.1 20 0.2 0.90 ok\n"
        "base 0.58 330 7e-5 0.02 0.5 1  9 0.1 60 0.6 0.80 ok\n"
        "base 0.58 100 7e-5 0.02 0.5 2 14 0.1 28 0.2 0.96 ok\n"
        "base 0.58 100 7e-5 0.02 0.5 3 12 0.1 24 0.2 0.99 ok\n"
        "base 0.58 330 7e-5 0.02 0.5 2 nan nan nan nan nan failed\n"
        "base 0.60 100 7e-5 0.02 0.5 1  5 0.5 10 1.0 0.99 ok\n"
        "base 0.60 100 7e-5 0.02 0.5 2  5 0.5 10 1.0 0.98 ok\n"
    );
    const resultsTable t(is, "results.dat");
    const std::vector<studySeries> s = studySeries::read(t, "base");
    ASSERT_EQ(s.size(), 1u);
    EXPECT_EQ(s[0].nPoints(), 3u);
    EXPECT_EQ(s[0].nAveraged(), 2u);
    EXPECT_EQ(s[0].skipped(), 1u);

    // Three packings that scatter: the error is their standard error
    const flowCurve& c = s[0].curves()[0];
    ASSERT_EQ(c.size(), 2u);
    EXPECT_DOUBLE_EQ(c.gammaDot[0], 100);
    EXPECT_DOUBLE_EQ(c.packings[0], 3);
    EXPECT_DOUBLE_EQ(c.etaR[0], 12);
    EXPECT_NEAR(c.etaRErr[0], 2/std::sqrt(3.0), 1e-12);
    EXPECT_DOUBLE_EQ(c.tau[0], 24);
    EXPECT_NEAR(c.tauErr[0], 4/std::sqrt(3.0), 1e-12);
    EXPECT_NEAR(c.Cmax[0], (0.90 + 0.96 + 0.99)/3, 1e-12);

    // One packing: as measured
    EXPECT_DOUBLE_EQ(c.packings[1], 1);
    EXPECT_DOUBLE_EQ(c.etaR[1], 9);
    EXPECT_DOUBLE_EQ(c.tauErr[1], 0.6);

    // Two packings that agree: no smaller than their own errors combined
    const flowCurve& d = s[0].curves()[1];
    ASSERT_EQ(d.size(), 1u);
    EXPECT_DOUBLE_EQ(d.etaR[0], 5);
    EXPECT_NEAR(d.etaRErr[0], std::sqrt(0.5)/2, 1e-12);
    EXPECT_NEAR(d.tauErr[0], std::sqrt(2.0)/2, 1e-12);
}


TEST(StudySeries, MissingColumnOrBadValueIsNamed)
{
    std::istringstream noStatus("# group phi gammaDot\nbase 0.3 100\n");
    const resultsTable t(noStatus, "old.dat");
    const std::string msg = errorOf([&]() { studySeries::read(t, "base"); });
    EXPECT_NE(msg.find("old.dat"), std::string::npos) << msg;
    EXPECT_NE(msg.find("'status'"), std::string::npos) << msg;

    std::istringstream negative
    (
        "# group phi gammaDot Dmax mu muP eta_r eta_r_err tau tau_err status\n"
        "base 0.3 100 7e-5 0.02 0.5 3 0.1 -6 0.1 ok\n"
    );
    const resultsTable n(negative, "neg.dat");
    const std::string bad = errorOf([&]() { studySeries::read(n, "base"); });
    EXPECT_NE(bad.find("neg.dat:2"), std::string::npos) << bad;
    EXPECT_NE(bad.find("'tau'"), std::string::npos) << bad;
}


// ************************************************************************* //
