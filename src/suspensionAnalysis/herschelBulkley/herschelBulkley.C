/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "herschelBulkley.H"
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::suspensionAnalysis::herschelBulkley::linearPart
Foam::suspensionAnalysis::herschelBulkley::fitAt(const double n) const
{
    // Weighted sums of the normal equations of tau = tau_y + Kref x^n
    double S = 0, Sx = 0, Sxx = 0, Sy = 0, Sxy = 0;
    std::vector<double> xn(x_.size());
    for (std::size_t i = 0; i < x_.size(); ++i)
    {
        xn[i] = std::pow(x_[i], n);
        const double w = 1/(sigma_[i]*sigma_[i]);
        S += w;
        Sx += w*xn[i];
        Sxx += w*xn[i]*xn[i];
        Sy += w*tau_[i];
        Sxy += w*xn[i]*tau_[i];
    }
    const double det = S*Sxx - Sx*Sx;

    linearPart f;
    if (!(det > 1e-12*S*Sxx))
    {
        // x^n the same at every rate (to rounding): tau_y alone
        f.tauY = Sy/S;
        f.Kref = 0;
        f.sigmaTauY = std::sqrt(1/S);
        f.sigmaKref = 0;
        f.chi2 = 0;
        for (std::size_t i = 0; i < x_.size(); ++i)
        {
            const double r = (tau_[i] - f.tauY)/sigma_[i];
            f.chi2 += r*r;
        }
        return f;
    }
    f.tauY = (Sxx*Sy - Sx*Sxy)/det;
    f.Kref = (S*Sxy - Sx*Sy)/det;
    f.sigmaTauY = std::sqrt(Sxx/det);
    f.sigmaKref = std::sqrt(S/det);
    if (f.tauY < 0)
    {
        // The bound tau_y >= 0 is active: the one-parameter fit through 0
        f.tauY = 0;
        f.Kref = Sxy/Sxx;
        f.sigmaKref = std::sqrt(1/Sxx);
    }
    f.chi2 = 0;
    for (std::size_t i = 0; i < x_.size(); ++i)
    {
        const double r = (tau_[i] - f.tauY - f.Kref*xn[i])/sigma_[i];
        f.chi2 += r*r;
    }
    return f;
}


void Foam::suspensionAnalysis::herschelBulkley::set
(
    const double n,
    const double nLow,
    const double nHigh,
    const double s
)
{
    const linearPart f = fitAt(n);
    const double k = std::sqrt(opts_.deltaChi2*s);
    const double toK = std::pow(gammaDotRef_, -n);

    // tau_y and K over the n interval (its ends and the grid inside)
    double tyMin = f.tauY, tyMax = f.tauY;
    double KMin = f.Kref*toK, KMax = KMin;
    auto include = [&](const double m)
    {
        const linearPart g = fitAt(m);
        const double K = g.Kref*std::pow(gammaDotRef_, -m);
        tyMin = std::min(tyMin, g.tauY);
        tyMax = std::max(tyMax, g.tauY);
        KMin = std::min(KMin, K);
        KMax = std::max(KMax, K);
    };
    if (nHigh > nLow)
    {
        include(nLow);
        include(nHigh);
        for (int j = 0; opts_.nMin + j*opts_.nStep < nHigh; ++j)
        {
            if (opts_.nMin + j*opts_.nStep > nLow)
            {
                include(opts_.nMin + j*opts_.nStep);
            }
        }
    }

    n_ = estimate{n, nLow, nHigh};
    tauY_.value = f.tauY;
    tauY_.low = tyMin - k*f.sigmaTauY;
    tauY_.high = tyMax + k*f.sigmaTauY;
    tauYSigma_ = 0.5*(tauY_.high - tauY_.low)/std::sqrt(opts_.deltaChi2);
    tauY_.low = std::max(0.0, tauY_.low);
    K_ = estimate
    {
        f.Kref*toK, KMin - k*f.sigmaKref*toK, KMax + k*f.sigmaKref*toK
    };
    chi2_ = f.chi2;
}


bool Foam::suspensionAnalysis::herschelBulkley::profile()
{
    const int nGrid =
        1 + int(std::floor((opts_.nMax - opts_.nMin)/opts_.nStep + 1e-9));
    std::vector<double> chi2(nGrid);
    int jMin = 0;
    for (int j = 0; j < nGrid; ++j)
    {
        chi2[j] = fitAt(opts_.nMin + j*opts_.nStep).chi2;
        if (chi2[j] < chi2[jMin])
        {
            jMin = j;
        }
    }
    auto nAt = [&](const int j) { return opts_.nMin + j*opts_.nStep; };

    // The minimum between grid points, by a parabola through its neighbours
    double nBest = nAt(jMin);
    double chi2Min = chi2[jMin];
    if (jMin > 0 && jMin < nGrid - 1)
    {
        const double c = chi2[jMin - 1] - 2*chi2[jMin] + chi2[jMin + 1];
        if (c > 0)
        {
            const double shift = 0.5*(chi2[jMin - 1] - chi2[jMin + 1])/c;
            const double m =
                nAt(jMin) + std::max(-1.0, std::min(1.0, shift))*opts_.nStep;
            const double c2 = fitAt(m).chi2;
            if (c2 < chi2Min)
            {
                nBest = m;
                chi2Min = c2;
            }
        }
    }

    const double s = dof_ > 0 ? std::max(1.0, chi2Min/dof_) : 1.0;
    const double limit = chi2Min + opts_.deltaChi2*s;

    // The region below the limit connected to the minimum
    auto crossing = [&](const int inside, const int outside)
    {
        const double f = (limit - chi2[inside])/(chi2[outside] - chi2[inside]);
        return nAt(inside) + f*(nAt(outside) - nAt(inside));
    };
    int lo = jMin;
    while (lo > 0 && chi2[lo - 1] <= limit)
    {
        --lo;
    }
    int hi = jMin;
    while (hi < nGrid - 1 && chi2[hi + 1] <= limit)
    {
        ++hi;
    }
    const bool atLow = lo == 0;
    const bool atHigh = hi == nGrid - 1;
    if (atLow && atHigh)
    {
        note_ = "n not determined (its interval spans the whole grid)";
        return false;
    }
    const double nLow = atLow ? opts_.nMin : crossing(lo, lo - 1);
    const double nHigh = atHigh ? nAt(nGrid - 1) : crossing(hi, hi + 1);
    if (atLow || atHigh)
    {
        std::ostringstream os;
        os  << "the n interval reaches the end " << (atLow ? nLow : nHigh)
            << " of the grid";
        note_ = os.str();
    }
    set(nBest, std::min(nLow, nBest), std::max(nHigh, nBest), s);
    return true;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::suspensionAnalysis::herschelBulkley::herschelBulkley
(
    const std::vector<double>& gammaDot,
    const std::vector<double>& tau,
    const std::vector<double>& tauErr,
    const options& opts
)
:
    opts_(opts),
    gammaDotRef_(1),
    tauYSigma_(0),
    chi2_(0),
    dof_(0),
    fixedN_(false),
    valid_(false)
{
    const std::size_t N = gammaDot.size();
    if (tau.size() != N || tauErr.size() != N)
    {
        throw std::invalid_argument
        (
            "herschelBulkley: sizes of gammaDot, tau, tau_err differ"
        );
    }
    std::vector<double> rates;
    double lnSum = 0;
    for (std::size_t i = 0; i < N; ++i)
    {
        if (!(gammaDot[i] > 0) || !(tau[i] > 0) || tauErr[i] < 0)
        {
            throw std::invalid_argument
            (
                "herschelBulkley: gammaDot and tau must be > 0, tau_err >= 0"
            );
        }
        lnSum += std::log(gammaDot[i]);
        if
        (
            std::none_of
            (
                rates.begin(), rates.end(),
                [&](double g) { return std::abs(g - gammaDot[i]) <= 1e-9*g; }
            )
        )
        {
            rates.push_back(gammaDot[i]);
        }
    }
    if (rates.size() < 2)
    {
        note_ = "no fit: fewer than 2 distinct shear rates";
        return;
    }
    valid_ = true;
    gammaDotRef_ = std::exp(lnSum/N);
    for (std::size_t i = 0; i < N; ++i)
    {
        x_.push_back(gammaDot[i]/gammaDotRef_);
        tau_.push_back(tau[i]);
        sigma_.push_back(std::max(tauErr[i], opts_.relErrFloor*tau[i]));
    }

    if (int(rates.size()) < opts_.minRates)
    {
        std::ostringstream os;
        os  << "n not determined (" << rates.size() << " distinct shear rates, "
            << "fewer than " << opts_.minRates << ")";
        note_ = os.str();
    }
    else
    {
        dof_ = int(N) - 3;
        if (profile())
        {
            return;
        }
    }

    // Fallback: n fixed, the intervals of the linear fit at that n
    fixedN_ = true;
    dof_ = int(N) - 2;
    const double c = fitAt(opts_.fixedN).chi2;
    const double s = dof_ > 0 ? std::max(1.0, c/dof_) : 1.0;
    set(opts_.fixedN, opts_.fixedN, opts_.fixedN, s);
    std::ostringstream os;
    os  << note_ << ": n fixed at " << opts_.fixedN;
    note_ = os.str();
}


Foam::suspensionAnalysis::herschelBulkley::herschelBulkley
(
    const std::vector<double>& gammaDot,
    const std::vector<double>& tau,
    const std::vector<double>& tauErr
)
:
    herschelBulkley(gammaDot, tau, tauErr, options())
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

double Foam::suspensionAnalysis::herschelBulkley::operator()
(
    const double gammaDot
) const
{
    return tauY_.value + K_.value*std::pow(gammaDot, n_.value);
}


// ************************************************************************* //
