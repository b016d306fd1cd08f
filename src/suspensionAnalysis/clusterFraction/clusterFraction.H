/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::suspensionAnalysis::clusterFraction

Description
    The largest contact cluster C_max = N_pc/N_ps against phi: per phi
    the mean over the shear rates and its spread (the standard deviation
    over the shear rates, not an error of the mean: below phi_d C_max
    depends on gammaDot), and its value at phi_d, interpolated linearly
    between the neighbouring phi, with the interval from interpolating at
    the ends of phi_d's interval.

SourceFiles
    clusterFraction.C

\*---------------------------------------------------------------------------*/

#ifndef suspensionAnalysis_clusterFraction_H
#define suspensionAnalysis_clusterFraction_H

#include "estimate.H"
#include "flowCurve.H"
#include <vector>

namespace Foam
{
namespace suspensionAnalysis
{

/*---------------------------------------------------------------------------*\
                       Class clusterFraction Declaration
\*---------------------------------------------------------------------------*/

class clusterFraction
{
public:

    //- C_max of one phi
    struct point
    {
        double phi;
        double mean;

        //- Standard deviation over the shear rates (0 for one rate)
        double spread;

        int n;
    };


private:

    // Private Data

        std::vector<point> points_;
        bool found_;
        estimate atPhiD_;


public:

    // Constructors

        //- From the flow curves (those without C_max are left out) and
        //  phi_d with its interval
        clusterFraction
        (
            const std::vector<flowCurve>& curves,
            const estimate& phiD
        );


    // Member Functions

        //- Per phi, in increasing phi
        const std::vector<point>& points() const
        {
            return points_;
        }

        //- Mean C_max at phi, linear between neighbours; false outside
        //  the range of phi
        bool interpolate(const double phi, double& Cmax) const;

        //- Whether phi_d lies within the phi of the points
        bool found() const
        {
            return found_;
        }

        //- C_max at phi_d with its interval
        const estimate& atPhiD() const
        {
            return atPhiD_;
        }
};

} // End namespace suspensionAnalysis
} // End namespace Foam

#endif

// ************************************************************************* //
