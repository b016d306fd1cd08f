/*---------------------------------------------------------------------------*\
  lbmDemFoam: test tool
-------------------------------------------------------------------------------
Description
    Writes a results table of a synthetic study, in the columns of the
    sweep runner's table, from the flow curves of the unit tests
    (tests/unit/testAnalysis/syntheticStudy.H: known phi_d, beta_eta =
    1.434, beta_tau = 1.476, 2.5 % noise):
    - group base: eta_f 0.0206 Pa s, mu_p 0.5, D_p 7.1e-5 m, phi_d 0.505,
      with phi 0.2, 0.3 and 0.4 besides 0.43-0.49 below phi_d;
    - group friction: D_p 8.931e-4 m, mu_p 0.25 (phi_d 0.555) and 1.0
      (phi_d 0.455);
    - group size: D_p 8.931e-4 and 4.566e-3 m, phi_d 0.505;
    stresses and rates scaled with D_p/7.1e-5 m (the same states: X/D_p
    as in the base group);
    C_max a logistic step about phi_d, one row per group not ok.

Usage
    writeSyntheticStudy [seed] > results.dat

\*---------------------------------------------------------------------------*/

#include "syntheticStudy.H"
#include <cstdio>
#include <cstdlib>
#include <string>

namespace
{

struct seriesSpec
{
    std::string group;
    double muP, Dp, phiD, scale;
};


//- phi below and above phi_d as in the base group, rounded to 0.001
std::vector<double> grid(const double phiD, const double from, const double to)
{
    std::vector<double> phi;
    for (double d = from; d <= to + 1e-9; d += 0.01)
    {
        phi.push_back(std::round(1000*(phiD + d))/1000);
    }
    return phi;
}

} // End anonymous namespace


int main(int argc, char** argv)
{
    const unsigned seed = argc > 1 ? unsigned(std::atoi(argv[1])) : 1;
    const std::vector<seriesSpec> specs
    {
        {"base", 0.5, 7.1e-5, 0.505, 1},
        {"friction", 0.25, 8.931e-4, 0.555, 8.931e-4/7.1e-5},
        {"friction", 1.0, 8.931e-4, 0.455, 8.931e-4/7.1e-5},
        {"size", 0.5, 8.931e-4, 0.505, 8.931e-4/7.1e-5},
        {"size", 0.5, 4.566e-3, 0.505, 4.566e-3/7.1e-5}
    };

    std::printf
    (
        "# group point phi gammaDot Dmax mu muP eta_r eta_r_err tau tau_err"
        " P mu_e I_v C_max Z strain steady Re_p kappa Re_sim tauLB steps"
        " wallTime status\n"
    );
    int point = 0;
    for (std::size_t s = 0; s < specs.size(); ++s)
    {
        const seriesSpec& spec = specs[s];
        syntheticStudy::parameters P;
        P.phiD = spec.phiD;
        P.phiBelow = grid(spec.phiD, -0.075, -0.015);
        P.phiAbove = grid(spec.phiD, 0.015, 0.095);
        if (spec.group == "base")
        {
            // Dilute points as in the reduced study: they bound the
            // divergence of 1/eta_r
            P.phiBelow.insert(P.phiBelow.begin(), {0.2, 0.3, 0.4});
        }
        const std::vector<Foam::suspensionAnalysis::flowCurve> curves =
            P.curves(seed + 17*s);
        for (const auto& c : curves)
        {
            for (std::size_t i = 0; i < c.size(); ++i)
            {
                const double g = c.gammaDot[i]*spec.scale;
                const double tau = c.tau[i]*spec.scale;
                const double pressure = 2*tau;
                const double Cmax =
                    1/(1 + std::exp(-(c.phi - spec.phiD + 0.01)/0.015))
                   *(1 - 0.05*std::log10(c.gammaDot[i]));
                std::printf
                (
                    "%s %d %.3f %.6g %.6g %.6g %.3g %.6g %.6g %.6g %.6g %.6g"
                    " %.4g %.4g %.4f 4.1 10 1 0.01 1e-5 0.05 0.9 20000 100"
                    " ok\n",
                    spec.group.c_str(), ++point, c.phi, g, spec.Dp, P.etaF,
                    spec.muP, c.etaR[i], c.etaRErr[i], tau,
                    c.tauErr[i]*spec.scale,
                    pressure, tau/pressure, P.etaF*g/pressure, Cmax
                );
            }
        }
        std::printf
        (
            "%s %d %.3f 100 %.6g %.6g %.3g nan nan nan nan nan nan nan nan"
            " nan nan 0 nan nan nan 0.9 0 5 diverged\n",
            spec.group.c_str(), ++point, spec.phiD + 0.1, spec.Dp, P.etaF,
            spec.muP
        );
    }
    return 0;
}

// ************************************************************************* //
