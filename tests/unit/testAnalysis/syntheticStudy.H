/*---------------------------------------------------------------------------*\
  lbmDemFoam: synthetic flow curves with known phi_d, exponents and yield
  stress, for the tests of libsuspensionAnalysis
\*---------------------------------------------------------------------------*/

#ifndef syntheticStudy_H
#define syntheticStudy_H

#include "flowCurve.H"
#include <cmath>
#include <random>
#include <vector>

namespace syntheticStudy
{

using Foam::suspensionAnalysis::flowCurve;

//- Shear rates from g0 to g1, log-spaced
inline std::vector<double> logSpaced
(
    const double g0,
    const double g1,
    const int n
)
{
    std::vector<double> g;
    for (int i = 0; i < n; ++i)
    {
        g.push_back(g0*std::pow(g1/g0, double(i)/(n - 1)));
    }
    return g;
}


//- The study's form with known parameters:
//  below phi_d  eta_r^-1 = d^betaEta f(tau/d^betaTau),
//               f(s) = f0 (1 + (s/s0)^m)^p  (flat, then rising),
//               tau = eta_f gammaDot eta_r solved for tau;
//  above phi_d  tau = A d^betaTau + K0 d^(betaTau - n (betaEta + betaTau))
//               gammaDot^n, the Herschel-Bulkley law whose K makes the
//               points collapse exactly with the same exponents;
//  d = |phi_d - phi|. f and g are fixed (s0, K0 do not follow phi_d), so
//  that the shapes of the curves near phi_d carry where it lies. With the
//  defaults the curve at phi = 0.49 reaches its crossover stress near the
//  lowest rate and at 0.52 tau_y is 0.3 K gammaDot^n there. Noise: tau
//  (1 + noise N(0,1)), with tau_err and eta_r_err at that relative level.
struct parameters
{
    double phiD = 0.505;
    double betaEta = 1.434;
    double betaTau = 1.476;
    double etaF = 0.0206;

    double f0 = 1;
    double s0 = 8000;
    double m = 1;
    double p = 0.5;

    double A = 5000;
    double K0 = 37;
    double n = 0.5;

    std::vector<double> phiBelow{0.43, 0.44, 0.45, 0.46, 0.47, 0.48, 0.49};
    std::vector<double> phiAbove
        {0.52, 0.53, 0.54, 0.55, 0.56, 0.57, 0.58, 0.59, 0.60};
    std::vector<double> gammaDot = logSpaced(1, 100, 6);

    double noise = 0.025;

    //- tau_y at phi > phi_d
    double yieldStress(const double phi) const
    {
        return A*std::pow(phi - phiD, betaTau);
    }

    //- eta_r^-1 at stress tau below phi_d
    double inverseViscosity(const double phi, const double tau) const
    {
        const double d = phiD - phi;
        const double s = tau/std::pow(d, betaTau);
        return std::pow(d, betaEta)*f0*std::pow(1 + std::pow(s/s0, m), p);
    }

    //- Noise-free stress at a shear rate
    double stress(const double phi, const double g) const
    {
        if (phi > phiD)
        {
            const double d = phi - phiD;
            return yieldStress(phi)
              + K0*std::pow(d, betaTau - n*(betaEta + betaTau))*std::pow(g, n);
        }
        // tau eta_r^-1(tau) = eta_f gammaDot: increasing in tau, bisect
        // in ln tau
        double lo = std::log(1e-12), hi = std::log(1e12);
        for (int it = 0; it < 200; ++it)
        {
            const double mid = 0.5*(lo + hi);
            const double t = std::exp(mid);
            (t*inverseViscosity(phi, t) > etaF*g ? hi : lo) = mid;
        }
        return std::exp(0.5*(lo + hi));
    }

    //- Flow curve of one phi
    flowCurve curve(const double phi, std::mt19937& rng) const
    {
        std::normal_distribution<double> normal(0, 1);
        flowCurve c;
        c.phi = phi;
        for (const double g : gammaDot)
        {
            const double tau = stress(phi, g)*(1 + noise*normal(rng));
            const double etaR = tau/(etaF*g);
            c.gammaDot.push_back(g);
            c.tau.push_back(tau);
            c.tauErr.push_back(noise*tau);
            c.etaR.push_back(etaR);
            c.etaRErr.push_back(noise*etaR);
        }
        return c;
    }

    //- All curves, in increasing phi
    std::vector<flowCurve> curves(const unsigned seed) const
    {
        std::mt19937 rng(seed);
        std::vector<flowCurve> all;
        for (const double phi : phiBelow)
        {
            all.push_back(curve(phi, rng));
        }
        for (const double phi : phiAbove)
        {
            all.push_back(curve(phi, rng));
        }
        return all;
    }
};

} // End namespace syntheticStudy

#endif

// ************************************************************************* //
