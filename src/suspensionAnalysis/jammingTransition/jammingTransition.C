/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "jammingTransition.H"
#include "linearFit.H"
#include <algorithm>
#include <cmath>
#include <sstream>

// * * * * * * * * * * * * * * * Static Functions  * * * * * * * * * * * * * //

Foam::suspensionAnalysis::jammingTransition::curvature
Foam::suspensionAnalysis::jammingTransition::fitCurvature
(
    const flowCurve& curve,
    const double relErrFloor
)
{
    curvature k;
    k.phi = curve.phi;
    k.nPoints = int(curve.size());

    std::vector<double> x, distinct;
    Eigen::VectorXd y(curve.size()), sigma(curve.size());
    for (std::size_t i = 0; i < curve.size(); ++i)
    {
        x.push_back(std::log(curve.tau[i]));
        y(i) = -std::log(curve.etaR[i]);
        sigma(i) = std::max(curve.etaRErr[i]/curve.etaR[i], relErrFloor);
        if
        (
            std::none_of
            (
                distinct.begin(), distinct.end(),
                [&](double d) { return std::abs(d - x.back()) < 1e-9; }
            )
        )
        {
            distinct.push_back(x.back());
        }
    }
    if (curve.size() < 4 || distinct.size() < 3)
    {
        return k;
    }

    // Centred in x for conditioning; c does not depend on the centre
    k.xMin = *std::min_element(x.begin(), x.end());
    k.xMax = *std::max_element(x.begin(), x.end());
    const double x0 = 0.5*(k.xMin + k.xMax);
    const linearFit fit(linearFit::polynomial(x, 2, x0), y, sigma);

    k.c = fit[2];
    k.cErr = fit.sigma(2);
    k.b = fit[1] - 2*k.c*x0;
    k.a = fit[0] - fit[1]*x0 + k.c*x0*x0;
    k.slopeLow = fit[1] + 2*k.c*(k.xMin - x0);
    k.valid = true;
    return k;
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

std::size_t Foam::suspensionAnalysis::jammingTransition::signChange
(
    const std::vector<std::size_t>& list
) const
{
    const std::size_t n = nSide_;
    auto sign = [&](const std::size_t i)
    {
        const double c = curvatures_[list[i]].c;
        return c > 0 ? 1 : (c < 0 ? -1 : 0);
    };
    for (std::size_t i = n; i + n <= list.size(); ++i)
    {
        const int before = sign(i - 1);
        const int after = sign(i);
        if (before == 0 || after != -before)
        {
            continue;
        }
        bool robust = true;
        for (std::size_t k = 1; k <= n; ++k)
        {
            robust =
                robust && sign(i - k) == before && sign(i + k - 1) == after;
        }
        if (robust)
        {
            return i;
        }
    }
    return 0;
}


void Foam::suspensionAnalysis::jammingTransition::locate
(
    const std::vector<std::size_t>& list,
    const std::size_t i
)
{
    found_ = true;
    positiveBelow_ = curvatures_[list[i - 1]].c > 0;
    phiBefore_ = curvatures_[list[i - 1]].phi;
    phiAfter_ = curvatures_[list[i]].phi;

    // The curves of the fit: nSide on each side and any valid ones between
    const double from = curvatures_[list[i - nSide_]].phi;
    const double to = curvatures_[list[i + nSide_ - 1]].phi;
    std::vector<double> phi;
    std::vector<double> c, cErr;
    for (const curvature& k : curvatures_)
    {
        if (k.valid && k.phi >= from && k.phi <= to)
        {
            phi.push_back(k.phi);
            c.push_back(useBend_ ? k.bend() : k.c);
            cErr.push_back(useBend_ ? k.bendErr() : k.cErr);
        }
    }
    fitPhi_ = phi;

    const double phiRef = 0.5*(phiBefore_ + phiAfter_);
    const linearFit fit
    (
        linearFit::polynomial(phi, 1, phiRef),
        Eigen::Map<const Eigen::VectorXd>(c.data(), c.size()),
        Eigen::Map<const Eigen::VectorXd>(cErr.data(), cErr.size())
    );
    const double alpha = fit[0];
    const double beta = fit[1];

    if (positiveBelow_ ? !(beta < 0) : !(beta > 0))
    {
        // The line does not cross zero in the direction of the change
        phiD_ = estimate{phiRef, phiBefore_, phiAfter_};
        c0_ = alpha;
        dc_ = 0;
        note_ = "the fit of c(phi) does not cross zero in the direction of"
            " the sign change: phi_d is the middle of the bracket";
        return;
    }

    // Zero of alpha + beta (phi - phiRef); delta method for its variance
    const Eigen::MatrixXd S = fit.scaledCovariance();
    const double z = -alpha/beta;
    const double var =
        S(0, 0)/(beta*beta) - 2*alpha*S(0, 1)/(beta*beta*beta)
      + alpha*alpha*S(1, 1)/(beta*beta*beta*beta);
    const double h = fit.quantile95()*std::sqrt(std::max(0.0, var));

    auto clip = [&](const double v)
    {
        return std::max(phiBefore_, std::min(phiAfter_, v));
    };
    phiD_ = estimate
    {
        clip(phiRef + z), clip(phiRef + z - h), clip(phiRef + z + h)
    };
    c0_ = alpha + beta*(phiD_.value - phiRef);
    dc_ = beta;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::suspensionAnalysis::jammingTransition::jammingTransition
(
    const std::vector<flowCurve>& curves,
    const int nSide,
    const bool useBend
)
:
    nSide_(std::max(1, nSide)),
    useBend_(useBend),
    found_(false),
    significant_(false),
    positiveBelow_(true),
    phiBefore_(0),
    phiAfter_(0),
    c0_(0),
    dc_(0)
{
    std::vector<std::size_t> all, significant;
    for (const flowCurve& curve : curves)
    {
        curvatures_.push_back(fitCurvature(curve));
        const curvature& k = curvatures_.back();
        if (k.valid)
        {
            all.push_back(curvatures_.size() - 1);
            if (std::abs(k.c) > 2*k.cErr)
            {
                significant.push_back(curvatures_.size() - 1);
            }
        }
    }
    auto byPhi = [&](std::size_t a, std::size_t b)
    {
        return curvatures_[a].phi < curvatures_[b].phi;
    };
    std::sort(all.begin(), all.end(), byPhi);
    std::sort(significant.begin(), significant.end(), byPhi);

    if (const std::size_t i = signChange(significant))
    {
        locate(significant, i);
        significant_ = found_;
    }
    else if (const std::size_t i = signChange(all))
    {
        locate(all, i);
        note_ = "sign change found among all curves, too few with"
            " |c| > 2 sigma_c" + (note_.empty() ? "" : "; " + note_);
    }
    else
    {
        int nPos = 0, nNeg = 0;
        for (const std::size_t i : all)
        {
            nPos += curvatures_[i].c > 0;
            nNeg += curvatures_[i].c < 0;
        }
        std::ostringstream os;
        os  << "no robust sign change of the curvature c (" << nSide_
            << " curves of each sign on each side) among " << all.size()
            << " curves: " << nPos << " with c > 0, " << nNeg << " with c < 0";
        note_ = os.str();
    }
    if (found_ && !positiveBelow_)
    {
        note_ += std::string(note_.empty() ? "" : "; ")
          + "c < 0 below phi_d, the opposite of flat-then-rising curves";
    }
}


// ************************************************************************* //
