/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::suspensionAnalysis::herschelBulkley

Description
    Herschel-Bulkley fit tau = tau_y + K gammaDot^n of one flow curve, with
    intervals. tau_y is the gammaDot -> 0 intercept, constrained >= 0.

    With all three parameters free the fit is ill-conditioned (tau_y, K
    and n trade off against each other), so n is profiled: on a grid of n
    (default 0.05..2.5, step 0.005) the fit is linear in (tau_y, K) and
    solved by weighted least squares, weights 1/sigma^2 with sigma =
    max(tau_err, 1 % of tau); where the unconstrained tau_y comes out < 0
    the fit is redone with tau_y = 0. n is the minimum of the chi^2
    profile (refined by a parabola through the neighbouring grid points).

    Intervals, at the level deltaChi2 (default 1: one standard error):
    - n: where chi^2(n) <= chi^2_min + deltaChi2 s, s = max(1,
      chi^2_min/dof) (dof = points - 3), the region connected to the
      minimum, its ends interpolated between grid points;
    - tau_y and K: their range over the n interval (they move with n),
      widened on each side by sqrt(deltaChi2 s) times their standard error
      from the linear covariance at n (the unconstrained one for tau_y).
      tau_y's interval is clipped at 0; K is in Pa s^n and its interval
      holds mostly the spread in n.

    With a single shear rate there is no fit (valid() is false). The fit
    falls back to n = fixedN (default 1) and says so (fixedN(),
    note()) when n cannot be determined: fewer than minRates (4) distinct
    shear rates, or an n interval that reaches both ends of the grid.
    Intervals are then those of the linear fit at that n.

SourceFiles
    herschelBulkley.C

\*---------------------------------------------------------------------------*/

#ifndef suspensionAnalysis_herschelBulkley_H
#define suspensionAnalysis_herschelBulkley_H

#include "estimate.H"
#include <string>
#include <vector>

namespace Foam
{
namespace suspensionAnalysis
{

/*---------------------------------------------------------------------------*\
                       Class herschelBulkley Declaration
\*---------------------------------------------------------------------------*/

class herschelBulkley
{
public:

    //- Settings of the fit
    struct options
    {
        double nMin = 0.05;
        double nMax = 2.5;
        double nStep = 0.005;

        //- n of the fallback
        double fixedN = 1;

        //- Floor of the relative error of tau
        double relErrFloor = 0.01;

        //- Level of the intervals (1: one standard error)
        double deltaChi2 = 1;

        //- Fewest distinct shear rates for a free n
        int minRates = 4;
    };


private:

    //- The linear fit at one n, K scaled to gammaDot/gammaDotRef
    struct linearPart
    {
        double tauY, Kref, sigmaTauY, sigmaKref, chi2;
    };


    // Private Data

        options opts_;

        //- Shear rates over their geometric mean (conditioning), stresses,
        //  errors
        std::vector<double> x_, tau_, sigma_;

        //- The geometric mean of the shear rates
        double gammaDotRef_;

        estimate tauY_, K_, n_;
        double tauYSigma_;
        double chi2_;
        int dof_;
        bool fixedN_;
        bool valid_;
        std::string note_;


    // Private Member Functions

        //- Weighted fit of (tau_y >= 0, K) at fixed n
        linearPart fitAt(const double n) const;

        //- Set the results from the fit at n, the interval [nLow, nHigh]
        //  and the covariance scale
        void set(const double n, const double nLow, const double nHigh,
            const double s);

        //- Profile n; false when it is ill-conditioned
        bool profile();


public:

    // Constructors

        //- Fit one flow curve; throws std::invalid_argument for sizes that
        //  differ or values that are not > 0 (tau_err >= 0)
        herschelBulkley
        (
            const std::vector<double>& gammaDot,
            const std::vector<double>& tau,
            const std::vector<double>& tauErr,
            const options& opts
        );

        //- Fit one flow curve with the default options
        herschelBulkley
        (
            const std::vector<double>& gammaDot,
            const std::vector<double>& tau,
            const std::vector<double>& tauErr
        );


    // Member Functions

        //- Whether there is a fit (at least 2 distinct shear rates)
        bool valid() const
        {
            return valid_;
        }

        //- The yield stress (Pa), >= 0
        const estimate& tauY() const
        {
            return tauY_;
        }

        //- The consistency K (Pa s^n)
        const estimate& K() const
        {
            return K_;
        }

        //- The flow index n
        const estimate& n() const
        {
            return n_;
        }

        //- Half-width of tau_y's unclipped interval over sqrt(deltaChi2):
        //  a standard error
        double tauYSigma() const
        {
            return tauYSigma_;
        }

        //- Whether tau_y > k standard errors
        bool significantYield(const double k = 2) const
        {
            return valid_ && tauY_.value > k*tauYSigma_;
        }

        //- Whether n was fixed (the fallback)
        bool fixedN() const
        {
            return fixedN_;
        }

        //- Why n was fixed, or that its interval reaches an end of the grid
        const std::string& note() const
        {
            return note_;
        }

        //- chi^2 at the fitted n
        double chi2() const
        {
            return chi2_;
        }

        //- Degrees of freedom (points - free parameters)
        int dof() const
        {
            return dof_;
        }

        //- The fitted stress at a shear rate
        double operator()(const double gammaDot) const;
};

} // End namespace suspensionAnalysis
} // End namespace Foam

#endif

// ************************************************************************* //
