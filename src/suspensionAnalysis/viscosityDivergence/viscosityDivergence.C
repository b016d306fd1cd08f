/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "viscosityDivergence.H"
#include "linearFit.H"
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::suspensionAnalysis::viscosityDivergence::viscosityDivergence
(
    const std::vector<flowCurve>& curves,
    const std::vector<jammingTransition::curvature>& curvatures,
    const std::vector<herschelBulkley>& fits,
    const options& opts
)
:
    phiYield_(std::numeric_limits<double>::infinity()),
    found_(false),
    beta_(0),
    prefactor_(0),
    nPoints_(0),
    threshold_(0)
{
    // The run of curves with a significant yield stress at the dense end
    for (std::size_t c = std::min(curves.size(), fits.size()); c-- > 0;)
    {
        if (!fits[c].significantYield(opts.yieldSignificance))
        {
            break;
        }
        phiYield_ = curves[c].phi;
    }

    points_ = criticalExponents::lowStressPoints
    (
        curves, curvatures, phiYield_, opts.maxPlateauSlope
    );
    // A curve that bends upwards may be shear thinning at its lowest rate
    // already: its value is uncertain by as much as the curve bends
    for (std::size_t i = 0, c = 0; i < points_.size(); ++i)
    {
        while (c < curves.size() && curves[c].phi != points_[i].phi)
        {
            ++c;
        }
        if (c < curvatures.size() && curvatures[c].c > 0)
        {
            const jammingTransition::curvature& k = curvatures[c];
            points_[i].lnErr = std::hypot(points_[i].lnErr, 0.25*k.bend());
        }
        points_[i].used = points_[i].used && !(points_[i].phi < opts.phiMin);
    }

    double phiBottom = 1, phiTop = -1;
    for (const criticalExponents::point& p : points_)
    {
        if (p.used)
        {
            ++nPoints_;
            phiBottom = std::min(phiBottom, p.phi);
            phiTop = std::max(phiTop, p.phi);
        }
    }
    std::ostringstream os;
    os  << nPoints_ << " plateau point(s)";
    if (nPoints_)
    {
        os  << " (phi " << phiBottom << " to " << phiTop << ")";
    }
    if (std::isfinite(phiYield_))
    {
        os  << " below phi " << phiYield_ << ", where the yield stress"
            << " begins";
    }
    if (nPoints_ < 4)
    {
        os  << ": need 4";
        note_ = os.str();
        return;
    }

    // chi^2 over phi_d in (phiTop, 1)
    std::size_t best = 0;
    for (double phiD = phiTop + opts.dPhi; phiD < 1; phiD += opts.dPhi)
    {
        double beta = 0, h = 0, C = 0, chi2 = 0;
        int n = 0;
        criticalExponents::fitLine(points_, phiD, -1, beta, h, C, n, &chi2);
        profile_.emplace_back(phiD, chi2);
        if (chi2 < profile_[best].second)
        {
            best = profile_.size() - 1;
        }
    }
    const double chi2Min = profile_[best].second;
    const int dof = nPoints_ - 3;
    const double s = std::max(1.0, chi2Min/dof);
    const double q = s > 1 ? linearFit::studentT95(dof) : 1.96;
    threshold_ = chi2Min + s*q*q;

    std::size_t lo = best, hi = best;
    while (lo > 0 && profile_[lo - 1].second <= threshold_)
    {
        --lo;
    }
    while (hi + 1 < profile_.size() && profile_[hi + 1].second <= threshold_)
    {
        ++hi;
    }
    if (best == 0 || best + 1 == profile_.size())
    {
        os  << ": the fit's chi^2 is least at phi_d = "
            << profile_[best].first << ", the end of the range searched"
            << " (above " << phiTop << ", below 1): the points do not"
            << " bound the divergence";
        note_ = os.str();
        return;
    }
    if (hi + 1 == profile_.size())
    {
        os  << ": the 95 % interval of phi_d reaches 1: the points do not"
            << " bound the divergence from above";
        note_ = os.str();
        return;
    }

    if (!(profile_[best].first < phiYield_))
    {
        os  << ": the fit's phi_d " << profile_[best].first << " lies where"
            << " every curve has a yield stress";
        note_ = os.str();
        return;
    }

    found_ = true;
    phiD_ = estimate
    {
        profile_[best].first,
        lo == 0 ? phiTop : profile_[lo].first,
        std::min(profile_[hi].first, phiYield_)
    };
    if (profile_[hi].first > phiYield_)
    {
        os  << "; the interval's upper end (" << profile_[hi].first
            << ") clipped to " << phiYield_;
    }
    double h = 0;
    int n = 0;
    criticalExponents::fitLine
    (
        points_, phiD_.value, -1, beta_, h, prefactor_, n
    );
    note_ = os.str();
}


// ************************************************************************* //
