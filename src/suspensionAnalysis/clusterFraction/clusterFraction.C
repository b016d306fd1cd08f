/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "clusterFraction.H"
#include <algorithm>
#include <cmath>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::suspensionAnalysis::clusterFraction::clusterFraction
(
    const std::vector<flowCurve>& curves,
    const estimate& phiD
)
:
    found_(false)
{
    for (const flowCurve& curve : curves)
    {
        const int n = int(curve.Cmax.size());
        if (n == 0)
        {
            continue;
        }
        double mean = 0;
        for (const double c : curve.Cmax)
        {
            mean += c/n;
        }
        double var = 0;
        for (const double c : curve.Cmax)
        {
            var += (c - mean)*(c - mean);
        }
        points_.push_back
        (
            point{curve.phi, mean, n > 1 ? std::sqrt(var/(n - 1)) : 0, n}
        );
    }
    std::sort
    (
        points_.begin(), points_.end(),
        [](const point& a, const point& b) { return a.phi < b.phi; }
    );

    double c = 0, cLow = 0, cHigh = 0;
    if
    (
        interpolate(phiD.value, c)
     && interpolate(phiD.low, cLow)
     && interpolate(phiD.high, cHigh)
    )
    {
        found_ = true;
        atPhiD_ = estimate
        {
            c,
            std::min(c, std::min(cLow, cHigh)),
            std::max(c, std::max(cLow, cHigh))
        };
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::suspensionAnalysis::clusterFraction::interpolate
(
    const double phi,
    double& Cmax
) const
{
    if
    (
        points_.empty()
     || phi < points_.front().phi
     || phi > points_.back().phi
    )
    {
        return false;
    }
    std::size_t i = 1;
    while (i < points_.size() && points_[i].phi < phi)
    {
        ++i;
    }
    if (i == points_.size())
    {
        Cmax = points_.back().mean;
        return true;
    }
    const point& a = points_[i - 1];
    const point& b = points_[i];
    const double f = b.phi > a.phi ? (phi - a.phi)/(b.phi - a.phi) : 0;
    Cmax = a.mean + f*(b.mean - a.mean);
    return true;
}


// ************************************************************************* //
