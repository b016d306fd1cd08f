/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::suspensionAnalysis::viscosityDivergence

Description
    phi_d from the divergence of the low-stress viscosity below it: the
    study's law eta_r^-1 = A (phi_d - phi)^beta_eta fitted with phi_d free,
    on the curves that are below phi_d without asking where phi_d is.

    That is the fallback of jammingTransition where the curves above phi_d
    cannot show their bend: in a small box the packings scatter more than
    the stress rises across the rates, and a Herschel-Bulkley curve whose
    yield stress dominates is concave in ln(1/eta_r) against ln tau all
    the same. The estimator needs no curve above phi_d, only the plateaus
    below it.

    The points are those of criticalExponents::lowStressPoints: eta_r^-1
    at the lowest shear rate, where the curve is on its plateau there
    (|dy/dx| <= maxSlope at the lowest stress, from the quadratic of
    jammingTransition), and only of the curves below phiYield, the lowest
    phi from which every curve has a significant Herschel-Bulkley yield
    stress (k standard errors): a dense curve flat by noise at its lowest
    rate cannot pose as a plateau. Curves below phiMin (default 0) are
    left out. At least 4 points are needed.

    The lowest rate's value lies above the plateau where the curve is
    already shear thinning there, which the plateau check cannot see
    within the noise: each point's error of ln value has, added in
    quadrature where the curve bends upwards (c > 0), a quarter of its
    bend c (x_max - x_min)^2, the curve's own departure from a straight
    line at mid-range. On the synthetic studies of the tests this takes
    the intervals from 21 to 30 of 30 holding the true phi_d (the bias,
    +0.003, stays).

    phi_d is profiled: on a grid of step dPhi from the highest point used
    to 1, ln eta_r^-1 against ln(phi_d - phi) is a weighted straight line
    (errors of ln value floored at 1 %) and phi_d the minimum of its chi^2.
    The 95 % interval is where chi^2 <= chi^2_min + s q^2, s = max(1,
    chi^2_min/dof) with dof = points - 3 and q Student's t for dof when
    s > 1, else 1.96. A minimum at either end of the grid, or an interval
    that reaches phi = 1, is no estimate: the points do not bound the
    divergence, and note() says so. The curves with a yield stress lie
    above phi_d (tau_y ~ (phi - phi_d)^beta_tau): the interval ends at
    phiYield at most, and a minimum beyond it is no estimate either.

SourceFiles
    viscosityDivergence.C

\*---------------------------------------------------------------------------*/

#ifndef suspensionAnalysis_viscosityDivergence_H
#define suspensionAnalysis_viscosityDivergence_H

#include "criticalExponents.H"
#include "estimate.H"
#include "flowCurve.H"
#include "herschelBulkley.H"
#include "jammingTransition.H"
#include <string>
#include <utility>
#include <vector>

namespace Foam
{
namespace suspensionAnalysis
{

/*---------------------------------------------------------------------------*\
                     Class viscosityDivergence Declaration
\*---------------------------------------------------------------------------*/

class viscosityDivergence
{
public:

    //- Settings
    struct options
    {
        //- Largest |slope| of a plateau at the lowest stress
        double maxPlateauSlope = 0.1;

        //- A yield stress is significant above this many standard errors
        double yieldSignificance = 2;

        //- Step of the grid of phi_d
        double dPhi = 2.5e-4;

        //- Curves below this phi are left out (the power law is the
        //  asymptote near phi_d; all are used by default)
        double phiMin = 0;
    };


private:

    // Private Data

        std::vector<criticalExponents::point> points_;
        double phiYield_;
        bool found_;
        estimate phiD_;
        double beta_, prefactor_;
        int nPoints_;

        //- (phi_d, chi^2) over the grid
        std::vector<std::pair<double, double>> profile_;

        //- chi^2 at the ends of the 95 % interval
        double threshold_;

        std::string note_;


public:

    // Constructors

        //- From the curves of one series in increasing phi, their
        //  curvatures (jammingTransition) and Herschel-Bulkley fits
        viscosityDivergence
        (
            const std::vector<flowCurve>& curves,
            const std::vector<jammingTransition::curvature>& curvatures,
            const std::vector<herschelBulkley>& fits,
            const options& opts
        );


    // Member Functions

        //- Whether phi_d was found
        bool found() const
        {
            return found_;
        }

        //- phi_d with its 95 % interval (when found)
        const estimate& phiD() const
        {
            return phiD_;
        }

        //- The exponent and prefactor at phi_d (when found)
        double beta() const
        {
            return beta_;
        }

        double prefactor() const
        {
            return prefactor_;
        }

        //- Points in the fit
        int nPoints() const
        {
            return nPoints_;
        }

        //- The candidate points, used or not
        const std::vector<criticalExponents::point>& points() const
        {
            return points_;
        }

        //- The lowest phi from which every curve has a significant yield
        //  stress; infinite where the densest curve has none
        double phiYield() const
        {
            return phiYield_;
        }

        //- chi^2 against phi_d
        const std::vector<std::pair<double, double>>& profile() const
        {
            return profile_;
        }

        //- The chi^2 that bounds the 95 % interval
        double threshold() const
        {
            return threshold_;
        }

        //- Why phi_d was not found, or how it was
        const std::string& note() const
        {
            return note_;
        }
};

} // End namespace suspensionAnalysis
} // End namespace Foam

#endif

// ************************************************************************* //
