/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "criticalExponents.H"
#include "linearFit.H"
#include <algorithm>
#include <cmath>
#include <sstream>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- Points closer to phi_d than this are left out (ln|phi - phi_d| diverges)
const double minDistance = 1e-6;

} // End anonymous namespace


// * * * * * * * * * * * * * * * Static Functions  * * * * * * * * * * * * * //

bool Foam::suspensionAnalysis::criticalExponents::fitLine
(
    const std::vector<point>& points,
    const double phiD,
    const int side,
    double& beta,
    double& halfWidth95,
    double& prefactor,
    int& nPoints,
    double* chi2
)
{
    std::vector<double> x, y, s;
    for (const point& p : points)
    {
        const double d = side*(p.phi - phiD);
        if (p.used && d > minDistance && p.value > 0)
        {
            x.push_back(std::log(d));
            y.push_back(std::log(p.value));
            s.push_back(p.lnErr);
        }
    }
    nPoints = int(x.size());
    if
    (
        nPoints < 2
     || *std::min_element(x.begin(), x.end())
     == *std::max_element(x.begin(), x.end())
    )
    {
        return false;
    }
    double x0 = 0;
    for (const double v : x)
    {
        x0 += v/nPoints;
    }
    const linearFit f
    (
        linearFit::polynomial(x, 1, x0),
        Eigen::Map<const Eigen::VectorXd>(y.data(), y.size()),
        Eigen::Map<const Eigen::VectorXd>(s.data(), s.size())
    );
    beta = f[1];
    halfWidth95 = f.halfWidth95(1);
    prefactor = std::exp(f[0] - f[1]*x0);
    if (chi2)
    {
        *chi2 = f.chi2();
    }
    return true;
}


Foam::suspensionAnalysis::criticalExponents::powerLaw
Foam::suspensionAnalysis::criticalExponents::fit
(
    const std::vector<point>& points,
    const estimate& phiD,
    const int side
)
{
    powerLaw law;
    double beta = 0, h = 0, C = 0;
    if (!fitLine(points, phiD.value, side, beta, h, C, law.nPoints))
    {
        std::ostringstream os;
        os  << law.nPoints << " usable point(s) "
            << (side < 0 ? "below" : "above") << " phi_d; need 2";
        law.note = os.str();
        return law;
    }
    law.found = true;
    law.prefactor = C;
    law.betaFit = estimate{beta, beta - h, beta + h};

    // The exponent with phi_d at the ends of its interval
    double lo = beta, hi = beta;
    for (const double end : {phiD.low, phiD.high})
    {
        double b = 0, hEnd = 0, CEnd = 0;
        int n = 0;
        if (fitLine(points, end, side, b, hEnd, CEnd, n))
        {
            lo = std::min(lo, b);
            hi = std::max(hi, b);
        }
        else
        {
            std::ostringstream os;
            os  << "no refit with phi_d = " << end << " (" << n
                << " point(s)): its uncertainty is not propagated there";
            law.note += (law.note.empty() ? "" : "; ") + os.str();
        }
    }
    law.beta = estimate
    {
        beta,
        beta - std::sqrt(h*h + (beta - lo)*(beta - lo)),
        beta + std::sqrt(h*h + (hi - beta)*(hi - beta))
    };
    return law;
}


std::vector<Foam::suspensionAnalysis::criticalExponents::point>
Foam::suspensionAnalysis::criticalExponents::lowStressPoints
(
    const std::vector<flowCurve>& curves,
    const std::vector<jammingTransition::curvature>& curvatures,
    const double phiD,
    const double maxSlope,
    const double relErrFloor
)
{
    std::vector<point> points;
    for (std::size_t c = 0; c < curves.size(); ++c)
    {
        const flowCurve& curve = curves[c];
        if (!(curve.phi < phiD) || curve.size() == 0)
        {
            continue;
        }
        const std::size_t i =
            std::min_element(curve.gammaDot.begin(), curve.gammaDot.end())
          - curve.gammaDot.begin();
        point p;
        p.phi = curve.phi;
        p.value = 1/curve.etaR[i];
        p.lnErr = std::max(curve.etaRErr[i]/curve.etaR[i], relErrFloor);
        p.used =
            c < curvatures.size() && curvatures[c].valid
         && std::abs(curvatures[c].slopeLow) <= maxSlope;
        points.push_back(p);
    }
    return points;
}


std::vector<Foam::suspensionAnalysis::criticalExponents::point>
Foam::suspensionAnalysis::criticalExponents::yieldStressPoints
(
    const std::vector<flowCurve>& curves,
    const std::vector<herschelBulkley>& fits,
    const double phiD,
    const double k
)
{
    std::vector<point> points;
    for (std::size_t c = 0; c < curves.size() && c < fits.size(); ++c)
    {
        if (!(curves[c].phi > phiD))
        {
            continue;
        }
        const herschelBulkley& hb = fits[c];
        point p;
        p.phi = curves[c].phi;
        p.value = hb.tauY().value;
        p.used = hb.significantYield(k);
        p.lnErr = p.used ? hb.tauYSigma()/p.value : 0;
        points.push_back(p);
    }
    return points;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::suspensionAnalysis::criticalExponents::criticalExponents
(
    const std::vector<point>& below,
    const std::vector<point>& above,
    const estimate& phiD
)
:
    below_(below),
    above_(above),
    eta_(fit(below, phiD, -1)),
    tau_(fit(above, phiD, 1))
{}


// ************************************************************************* //
