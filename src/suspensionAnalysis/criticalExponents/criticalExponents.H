/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::suspensionAnalysis::criticalExponents

Description
    The critical exponents about phi_d:
        eta_r^-1 ~ (phi_d - phi)^beta_eta    below phi_d
        tau_y    ~ (phi - phi_d)^beta_tau    above phi_d
    each a weighted straight line in log-log (errors of ln value).

    Below phi_d the value of a curve is its low-stress limit, taken as the
    measured eta_r^-1 at the lowest shear rate, used only where the curve
    is on its plateau there: |dy/dx| <= maxSlope (default 0.1) at the lowest
    stress, from the quadratic of jammingTransition. Close to phi_d the
    crossover stress falls below the stresses reached and the lowest point
    lies on the shear-thinning part, above the plateau; the check leaves
    such curves out. (The constant a of that quadratic is not used: it is
    y at tau = 1 Pa, not a limit.) Above phi_d the value is tau_y of the
    Herschel-Bulkley fit, used where tau_y exceeds k (default 2) standard
    errors.

    Intervals (95 %): the fit's own, at the central phi_d (Student's t when
    scaled by chi^2/dof), combined in quadrature on each side with the
    shift of the exponent when the line is refitted with phi_d at the ends
    of its interval.

SourceFiles
    criticalExponents.C

\*---------------------------------------------------------------------------*/

#ifndef suspensionAnalysis_criticalExponents_H
#define suspensionAnalysis_criticalExponents_H

#include "estimate.H"
#include "flowCurve.H"
#include "herschelBulkley.H"
#include "jammingTransition.H"
#include <string>
#include <vector>

namespace Foam
{
namespace suspensionAnalysis
{

/*---------------------------------------------------------------------------*\
                      Class criticalExponents Declaration
\*---------------------------------------------------------------------------*/

class criticalExponents
{
public:

    //- One point of a power law in |phi - phi_d|
    struct point
    {
        double phi = 0;

        //- eta_r^-1 or tau_y (Pa)
        double value = 0;

        //- Standard error of ln value
        double lnErr = 0;

        //- Whether the point enters the fit
        bool used = false;
    };

    //- value = prefactor |phi - phi_d|^beta
    struct powerLaw
    {
        bool found = false;

        //- With the uncertainty of phi_d (95 %)
        estimate beta;

        //- The fit's own 95 % interval at the central phi_d
        estimate betaFit;

        double prefactor = 0;
        int nPoints = 0;
        std::string note;
    };


private:

    // Private Data

        std::vector<point> below_, above_;
        powerLaw eta_, tau_;


    // Private Member Functions

        //- Fit of one branch (side -1 below phi_d, +1 above)
        static powerLaw fit
        (
            const std::vector<point>& points,
            const estimate& phiD,
            const int side
        );


public:

    // Constructors

        //- From the points of each branch and phi_d with its interval
        criticalExponents
        (
            const std::vector<point>& below,
            const std::vector<point>& above,
            const estimate& phiD
        );


    // Static Functions

        //- eta_r^-1 at the lowest shear rate of the curves below phiD,
        //  used where the curve is flat there; curvatures as returned by
        //  jammingTransition for the same curves
        static std::vector<point> lowStressPoints
        (
            const std::vector<flowCurve>& curves,
            const std::vector<jammingTransition::curvature>& curvatures,
            const double phiD,
            const double maxSlope = 0.1,
            const double relErrFloor = 0.01
        );

        //- tau_y of the curves above phiD, used where significant
        static std::vector<point> yieldStressPoints
        (
            const std::vector<flowCurve>& curves,
            const std::vector<herschelBulkley>& fits,
            const double phiD,
            const double k = 2
        );

        //- A straight line ln value = ln prefactor + beta ln|phi - phiD|
        //  through the used points on one side; false with fewer than 2;
        //  its chi^2 into chi2 where given
        static bool fitLine
        (
            const std::vector<point>& points,
            const double phiD,
            const int side,
            double& beta,
            double& halfWidth95,
            double& prefactor,
            int& nPoints,
            double* chi2 = nullptr
        );


    // Member Functions

        //- beta_eta and its fit
        const powerLaw& eta() const
        {
            return eta_;
        }

        //- beta_tau and its fit
        const powerLaw& tau() const
        {
            return tau_;
        }

        const std::vector<point>& belowPoints() const
        {
            return below_;
        }

        const std::vector<point>& abovePoints() const
        {
            return above_;
        }
};

} // End namespace suspensionAnalysis
} // End namespace Foam

#endif

// ************************************************************************* //
