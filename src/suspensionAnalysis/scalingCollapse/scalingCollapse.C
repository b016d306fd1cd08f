/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "scalingCollapse.H"
#include "linearFit.H"
#include <algorithm>
#include <cmath>
#include <stdexcept>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::suspensionAnalysis::scalingCollapse::add
(
    const std::vector<flowCurve>& curves,
    const scaling& s,
    const int set
)
{
    for (const flowCurve& curve : curves)
    {
        const double d = std::abs(s.phiD - curve.phi);
        if (d < 1e-6)
        {
            continue;
        }
        const branch side = curve.phi < s.phiD ? below : above;
        for (std::size_t i = 0; i < curve.size(); ++i)
        {
            scaledPoint p;
            p.phi = curve.phi;
            p.X = curve.tau[i]/(std::pow(d, s.betaTau)*s.Dp);
            p.Y = 1/(curve.etaR[i]*std::pow(d, s.betaEta));
            p.lnErr = std::max(curve.etaRErr[i]/curve.etaR[i], 0.01);
            p.side = side;
            p.set = set;
            p.residual = 0;
            points_.push_back(p);
        }
    }
}


void Foam::suspensionAnalysis::scalingCollapse::fit()
{
    double sumAll = 0;
    int nAll = 0;
    for (const branch b : {below, above})
    {
        std::vector<double> x, y, s;
        for (const scaledPoint& p : points_)
        {
            if (p.side == b)
            {
                x.push_back(std::log(p.X));
                y.push_back(std::log(p.Y));
                s.push_back(p.lnErr);
            }
        }
        found_[b] = false;
        quality_[b] = 0;
        lnX0_[b] = 0;
        lnXRange_[b][0] = lnXRange_[b][1] = 0;
        // Two points per coefficient at least
        const int degree = std::min(degree_, int(x.size())/2 - 1);
        if (degree < 1)
        {
            continue;
        }
        lnXRange_[b][0] = *std::min_element(x.begin(), x.end());
        lnXRange_[b][1] = *std::max_element(x.begin(), x.end());
        lnX0_[b] = 0.5*(lnXRange_[b][0] + lnXRange_[b][1]);
        if (lnXRange_[b][1] - lnXRange_[b][0] < 1e-12)
        {
            continue;
        }
        const linearFit f
        (
            linearFit::polynomial(x, degree, lnX0_[b]),
            Eigen::Map<const Eigen::VectorXd>(y.data(), y.size()),
            Eigen::Map<const Eigen::VectorXd>(s.data(), s.size())
        );
        curve_[b] = f.coefficients();
        found_[b] = true;

        double sum = 0;
        int k = 0;
        for (scaledPoint& p : points_)
        {
            if (p.side == b)
            {
                p.residual = f.residuals()(k++);
                sum += p.residual*p.residual;
            }
        }
        quality_[b] = std::sqrt(sum/k);
        sumAll += sum;
        nAll += k;
    }
    qualityAll_ = nAll ? std::sqrt(sumAll/nAll) : 0;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::suspensionAnalysis::scalingCollapse::scalingCollapse
(
    const std::vector<flowCurve>& curves,
    const scaling& s,
    const int degree
)
:
    degree_(degree),
    qualityAll_(0)
{
    add(curves, s, 0);
    fit();
}


Foam::suspensionAnalysis::scalingCollapse::scalingCollapse
(
    const std::vector<std::vector<flowCurve>>& series,
    const std::vector<scaling>& s,
    const int degree
)
:
    degree_(degree),
    qualityAll_(0)
{
    if (series.size() != s.size())
    {
        throw std::invalid_argument("scalingCollapse: one scaling per series");
    }
    for (std::size_t i = 0; i < series.size(); ++i)
    {
        add(series[i], s[i], int(i));
    }
    fit();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

double Foam::suspensionAnalysis::scalingCollapse::masterCurve
(
    const branch b,
    const double X
) const
{
    if (!found_[b])
    {
        return 0;
    }
    const double t = std::log(X) - lnX0_[b];
    double lnY = 0;
    for (int k = curve_[b].size() - 1; k >= 0; --k)
    {
        lnY = lnY*t + curve_[b](k);
    }
    return std::exp(lnY);
}


// ************************************************************************* //
