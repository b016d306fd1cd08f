/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::suspensionAnalysis::jammingTransition

Description
    The dividing solid fraction phi_d, from the change of shape of the
    curves eta_r^-1(tau) on log axes.

    Per phi, y = ln(1/eta_r) is fitted against x = ln(tau/Pa) by the
    weighted quadratic y = a + b x + c x^2 (errors eta_r_err/eta_r,
    floored at 1 %), giving the curvature c and its standard error.
    Sign convention: below phi_d a curve is flat at small tau (Newtonian
    plateau) and then rises (shear thinning): c > 0. Above phi_d there is
    a yield stress and y plunges as tau -> tau_y: c < 0. (The study words
    this "concave below phi_d, convex above"; what is looked for here is
    the sign change of c, in either direction; positiveBelow() tells
    which one was found.)

    The sign change taken is the first robust one in increasing phi among
    the curves whose |c| exceeds twice its error: the nSide (default 2)
    such curves before it share one sign and the nSide after it the other.
    Near phi_d |c| is small and noise can flip its sign, so a curve with an
    insignificant c neither makes nor breaks a change; it only enters the
    fit when it lies inside the bracket. (When too few curves are
    significant, all are used, and note() says so.) phi_d is the zero of a
    weighted linear fit against phi over those 2 nSide curves (and any in
    between); its 95 % interval comes from
    the covariance of that fit by the delta method (Student's t when the
    covariance is scaled by chi^2/dof), and the value and the interval are
    clipped to the bracket [phi before, phi after the change], which the
    sign change itself guarantees.

    What is fitted against phi is, by default, the bend c (x_max - x_min)^2
    of each curve over its own range of ln tau (four times the quadratic's
    departure from its chord at mid-range), with the sign of c. Curves
    above phi_d span a narrow range of stress, since tau_y dominates, so
    their c is large only because the window is narrow. On the 30
    synthetic studies of the tests the line through raw c put phi_d 0.008
    too low on average (in a bracket 0.03 wide) and with it beta_eta 0.33
    too low; through the bend 0.001 and 0.09. useBend = false fits c.

SourceFiles
    jammingTransition.C

\*---------------------------------------------------------------------------*/

#ifndef suspensionAnalysis_jammingTransition_H
#define suspensionAnalysis_jammingTransition_H

#include "estimate.H"
#include "flowCurve.H"
#include <string>
#include <vector>

namespace Foam
{
namespace suspensionAnalysis
{

/*---------------------------------------------------------------------------*\
                      Class jammingTransition Declaration
\*---------------------------------------------------------------------------*/

class jammingTransition
{
public:

    //- The quadratic fit of one curve, y = a + b x + c x^2
    struct curvature
    {
        double phi = 0;
        double a = 0;
        double b = 0;
        double c = 0;

        //- Standard error of c
        double cErr = 0;

        //- dy/dx at the lowest stress of the curve
        double slopeLow = 0;

        //- Range of x = ln tau
        double xMin = 0;
        double xMax = 0;

        int nPoints = 0;

        //- At least 4 points and 3 distinct stresses
        bool valid = false;

        //- c (xMax - xMin)^2: the bend over the curve's range
        double bend() const
        {
            return c*(xMax - xMin)*(xMax - xMin);
        }

        //- Standard error of the bend
        double bendErr() const
        {
            return cErr*(xMax - xMin)*(xMax - xMin);
        }
    };


private:

    // Private Data

        int nSide_;
        bool useBend_;
        std::vector<curvature> curvatures_;
        bool found_;
        bool significant_;
        bool positiveBelow_;
        estimate phiD_;

        //- The bracket of the sign change
        double phiBefore_, phiAfter_;

        //- The curves of the c(phi) fit
        std::vector<double> fitPhi_;

        //- The fitted line: bend (or c) = c0_ + dc_ (phi - phiD)
        double c0_, dc_;

        std::string note_;


    // Private Member Functions

        //- Index into list of the first robust sign change, or 0
        std::size_t signChange(const std::vector<std::size_t>& list) const;

        //- phi_d from the sign change at position i of list
        void locate(const std::vector<std::size_t>& list, const std::size_t i);


public:

    // Constructors

        //- From the flow curves of one series; nSide curves of each sign
        //  on each side of the change; useBend: fit the bend, else c
        explicit jammingTransition
        (
            const std::vector<flowCurve>& curves,
            const int nSide = 2,
            const bool useBend = true
        );


    // Static Functions

        //- The quadratic fit of one curve
        static curvature fitCurvature
        (
            const flowCurve& curve,
            const double relErrFloor = 0.01
        );


    // Member Functions

        //- Per curve, in the order given
        const std::vector<curvature>& curvatures() const
        {
            return curvatures_;
        }

        //- Whether a robust sign change was found
        bool found() const
        {
            return found_;
        }

        //- Whether it was found among the curves whose |c| exceeds twice
        //  its error (else among all: too few were significant)
        bool significant() const
        {
            return significant_;
        }

        //- phi_d with its 95 % interval (when found)
        const estimate& phiD() const
        {
            return phiD_;
        }

        //- Whether c > 0 below phi_d (the expected sign)
        bool positiveBelow() const
        {
            return positiveBelow_;
        }

        //- The last phi before and the first after the sign change
        double phiBefore() const
        {
            return phiBefore_;
        }

        double phiAfter() const
        {
            return phiAfter_;
        }

        //- The phi of the curves in the c(phi) fit
        const std::vector<double>& fitPhi() const
        {
            return fitPhi_;
        }

        //- Whether the bend (else c) was fitted against phi
        bool useBend() const
        {
            return useBend_;
        }

        //- The fitted line, bend (or c) against phi
        double fitted(const double phi) const
        {
            return c0_ + dc_*(phi - phiD_.value);
        }

        //- Why phi_d was not found, or a remark on how it was
        const std::string& note() const
        {
            return note_;
        }
};

} // End namespace suspensionAnalysis
} // End namespace Foam

#endif

// ************************************************************************* //
