/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "studySeries.H"
#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>
#include <stdexcept>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using namespace Foam::suspensionAnalysis;

bool same(const double a, const double b)
{
    return std::abs(a - b) <= 1e-6*std::max(std::abs(a), std::abs(b));
}


//- One parameter set of a group and its rows
struct parameterSet
{
    double etaF, muP, Dp;
    std::vector<std::size_t> rows;
};


//- A cell written as not a number ("nan", "-nan", "NaN": the forms C++
//  streams and awk write)
bool notANumber(std::string s)
{
    if (!s.empty() && (s[0] == '-' || s[0] == '+'))
    {
        s.erase(0, 1);
    }
    std::transform(s.begin(), s.end(), s.begin(), ::tolower);
    return s == "nan";
}


//- A cell that must be > 0 (or >= 0 with zeroAllowed)
double positive
(
    const resultsTable& t,
    const std::size_t row,
    const std::string& c,
    const bool zeroAllowed = false
)
{
    const double v = t.value(row, c);
    if (zeroAllowed ? v < 0 : !(v > 0))
    {
        std::ostringstream os;
        os  << t.name() << ":" << t.line(row) << ": column '" << c << "': "
            << v << " must be " << (zeroAllowed ? ">= 0" : "> 0");
        throw std::runtime_error(os.str());
    }
    return v;
}


//- The rows of a set as flow curves, one per phi
std::vector<flowCurve> curvesOf(const resultsTable& t, const parameterSet& set)
{
    const bool hasCmax = t.found("C_max");
    const bool hasShear = t.found("shearRatio");
    std::vector<flowCurve> curves;
    for (const std::size_t r : set.rows)
    {
        const double phi = positive(t, r, "phi");
        auto it = std::find_if
        (
            curves.begin(), curves.end(),
            [&](const flowCurve& c) { return std::abs(c.phi - phi) < 1e-6; }
        );
        if (it == curves.end())
        {
            curves.push_back(flowCurve());
            curves.back().phi = phi;
            it = curves.end() - 1;
        }
        it->gammaDot.push_back(positive(t, r, "gammaDot"));
        it->tau.push_back(positive(t, r, "tau"));
        it->tauErr.push_back(positive(t, r, "tau_err", true));
        it->etaR.push_back(positive(t, r, "eta_r"));
        it->etaRErr.push_back(positive(t, r, "eta_r_err", true));
        if (hasCmax)
        {
            it->Cmax.push_back(positive(t, r, "C_max", true));
        }
        if (hasShear)
        {
            it->shearRatio.push_back
            (
                notANumber(t.text(r, "shearRatio"))
              ? std::nan("") : t.value(r, "shearRatio")
            );
        }
    }
    return curves;
}


//- The points of a curve (sorted by gammaDot) at the same gammaDot, other
//  packings of one point, averaged into one
void averagePackings(flowCurve& c)
{
    if (c.packings.size() != c.size())
    {
        c.packings.assign(c.size(), 1);
    }
    flowCurve m;
    m.phi = c.phi;
    auto mean = [](const std::vector<double>& v, std::size_t i, std::size_t j)
    {
        double s = 0;
        for (std::size_t k = i; k < j; ++k)
        {
            s += v[k];
        }
        return s/(j - i);
    };
    // The larger of the scatter between the packings and their own errors
    // (one packing: its own error)
    auto error = [&]
    (
        const std::vector<double>& v,
        const std::vector<double>& err,
        std::size_t i,
        std::size_t j
    )
    {
        const double n = j - i;
        const double a = mean(v, i, j);
        double ss = 0, ee = 0;
        for (std::size_t k = i; k < j; ++k)
        {
            ss += (v[k] - a)*(v[k] - a);
            ee += err[k]*err[k];
        }
        const double between = n > 1 ? std::sqrt(ss/(n - 1)/n) : 0;
        return std::max(between, std::sqrt(ee)/n);
    };
    for (std::size_t i = 0; i < c.size();)
    {
        std::size_t j = i + 1;
        while (j < c.size() && same(c.gammaDot[j], c.gammaDot[i]))
        {
            ++j;
        }
        m.gammaDot.push_back(c.gammaDot[i]);
        m.tau.push_back(mean(c.tau, i, j));
        m.tauErr.push_back(error(c.tau, c.tauErr, i, j));
        m.etaR.push_back(mean(c.etaR, i, j));
        m.etaRErr.push_back(error(c.etaR, c.etaRErr, i, j));
        if (!c.Cmax.empty())
        {
            m.Cmax.push_back(mean(c.Cmax, i, j));
        }
        if (!c.shearRatio.empty())
        {
            m.shearRatio.push_back(mean(c.shearRatio, i, j));
        }
        double n = 0;
        for (std::size_t k = i; k < j; ++k)
        {
            n += c.packings[k];
        }
        m.packings.push_back(n);
        i = j;
    }
    c = std::move(m);
}


std::string number(const double v)
{
    std::ostringstream os;
    os.precision(4);
    os  << v;
    return os.str();
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::suspensionAnalysis::studySeries::studySeries
(
    const std::string& name,
    const std::string& group,
    const double etaF,
    const double muP,
    const double Dp,
    std::vector<flowCurve> curves,
    const std::size_t skipped
)
:
    name_(name),
    group_(group),
    etaF_(etaF),
    muP_(muP),
    Dp_(Dp),
    curves_(std::move(curves)),
    skipped_(skipped)
{
    std::sort
    (
        curves_.begin(), curves_.end(),
        [](const flowCurve& a, const flowCurve& b) { return a.phi < b.phi; }
    );
    for (flowCurve& c : curves_)
    {
        // Points of a curve in increasing gammaDot
        std::vector<std::size_t> order(c.size());
        std::iota(order.begin(), order.end(), 0);
        std::stable_sort
        (
            order.begin(), order.end(),
            [&](std::size_t a, std::size_t b)
            {
                return c.gammaDot[a] < c.gammaDot[b];
            }
        );
        auto permute = [&](std::vector<double>& v)
        {
            if (v.size() != order.size())
            {
                return;
            }
            std::vector<double> s(v.size());
            for (std::size_t i = 0; i < order.size(); ++i)
            {
                s[i] = v[order[i]];
            }
            v.swap(s);
        };
        permute(c.gammaDot);
        permute(c.tau);
        permute(c.tauErr);
        permute(c.etaR);
        permute(c.etaRErr);
        permute(c.Cmax);
        permute(c.shearRatio);
        permute(c.packings);
        averagePackings(c);
    }
}


// * * * * * * * * * * * * * * * Static Functions  * * * * * * * * * * * * * //

const std::vector<std::string>&
Foam::suspensionAnalysis::studySeries::requiredColumns()
{
    static const std::vector<std::string> names
    ({
        "group", "phi", "gammaDot", "tau", "tau_err", "eta_r", "eta_r_err",
        "mu", "muP", "Dmax", "status"
    });
    return names;
}


std::vector<std::string> Foam::suspensionAnalysis::studySeries::groups
(
    const resultsTable& table
)
{
    std::vector<std::string> g;
    for (std::size_t r = 0; r < table.size(); ++r)
    {
        const std::string& name = table.text(r, "group");
        if (std::find(g.begin(), g.end(), name) == g.end())
        {
            g.push_back(name);
        }
    }
    return g;
}


std::vector<Foam::suspensionAnalysis::studySeries>
Foam::suspensionAnalysis::studySeries::read
(
    const resultsTable& table,
    const std::string& group
)
{
    table.require(requiredColumns());

    std::vector<parameterSet> sets;
    std::size_t skipped = 0;
    for (std::size_t r = 0; r < table.size(); ++r)
    {
        if (table.text(r, "group") != group)
        {
            continue;
        }
        if (table.text(r, "status") != "ok")
        {
            ++skipped;
            continue;
        }
        const double etaF = positive(table, r, "mu");
        const double muP = positive(table, r, "muP", true);
        const double Dp = positive(table, r, "Dmax");
        auto it = std::find_if
        (
            sets.begin(), sets.end(),
            [&](const parameterSet& s)
            {
                return same(s.etaF, etaF) && same(s.muP, muP) && same(s.Dp, Dp);
            }
        );
        if (it == sets.end())
        {
            sets.push_back(parameterSet{etaF, muP, Dp, {}});
            it = sets.end() - 1;
        }
        it->rows.push_back(r);
    }
    if (sets.empty())
    {
        throw std::runtime_error
        (
            table.name() + ": no row of group '" + group + "' with status ok"
        );
    }

    // Name a series after the parameters that differ within the group
    std::vector<bool> differs(3, false);
    for (const parameterSet& s : sets)
    {
        differs[0] = differs[0] || !same(s.etaF, sets[0].etaF);
        differs[1] = differs[1] || !same(s.muP, sets[0].muP);
        differs[2] = differs[2] || !same(s.Dp, sets[0].Dp);
    }
    std::vector<studySeries> series;
    for (const parameterSet& s : sets)
    {
        std::string name(group);
        if (differs[0])
        {
            name += "-eta_f" + number(s.etaF);
        }
        if (differs[1])
        {
            name += "-mu_p" + number(s.muP);
        }
        if (differs[2])
        {
            name += "-D_p" + number(s.Dp);
        }
        series.push_back
        (
            studySeries
            (
                name, group, s.etaF, s.muP, s.Dp, curvesOf(table, s),
                sets.size() == 1 ? skipped : 0
            )
        );
    }
    if (sets.size() > 1)
    {
        // Skipped rows belong to the group, counted on its first series
        series[0].skipped_ = skipped;
    }
    return series;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

std::size_t Foam::suspensionAnalysis::studySeries::nPoints() const
{
    std::size_t n = 0;
    for (const flowCurve& c : curves_)
    {
        n += c.size();
    }
    return n;
}


std::size_t Foam::suspensionAnalysis::studySeries::nAveraged() const
{
    std::size_t n = 0;
    for (const flowCurve& c : curves_)
    {
        for (const double p : c.packings)
        {
            n += p > 1;
        }
    }
    return n;
}


// ************************************************************************* //
