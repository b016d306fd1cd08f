/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::suspensionAnalysis::studyAnalysis

Description
    The analysis of one series of the study, in the order each step needs
    the last: a Herschel-Bulkley fit per phi; the curvatures and phi_d
    (jammingTransition), and phi_d from the divergence of the plateau
    viscosity (viscosityDivergence); when phi_d is found, beta_eta and
    beta_tau about it (criticalExponents); when both are found, the
    collapse onto the master curves (scalingCollapse); and C_max against
    phi with its value at phi_d (clusterFraction, when the table has
    C_max).

    Which phi_d the rest uses is options::phiDFrom: by default
    (automatic) the curvature's where its sign change stands on curves
    whose curvature is significant, else the divergence's, else the
    curvature's change among all curves (which noise alone can make: on
    the reduced study with the lowest rate 10 1/s it put phi_d at 0.40,
    where eta_r is Newtonian within 1 %); or either alone.

SourceFiles
    studyAnalysis.C

\*---------------------------------------------------------------------------*/

#ifndef suspensionAnalysis_studyAnalysis_H
#define suspensionAnalysis_studyAnalysis_H

#include "studySeries.H"
#include "herschelBulkley.H"
#include "jammingTransition.H"
#include "viscosityDivergence.H"
#include "criticalExponents.H"
#include "scalingCollapse.H"
#include "clusterFraction.H"
#include <memory>
#include <string>
#include <vector>

namespace Foam
{
namespace suspensionAnalysis
{

/*---------------------------------------------------------------------------*\
                        Class studyAnalysis Declaration
\*---------------------------------------------------------------------------*/

class studyAnalysis
{
public:

    //- Where phi_d comes from
    enum class phiDMethod
    {
        automatic,      //!< curvature, else divergence
        curvature,      //!< jammingTransition only
        divergence      //!< viscosityDivergence only
    };

    //- Settings of the estimators
    struct options
    {
        phiDMethod phiDFrom = phiDMethod::automatic;

        herschelBulkley::options hb;

        //- Curves of each sign on each side of the sign change of c
        int nSide = 2;

        //- Fit the bend of the curves against phi (else c)
        bool useBend = true;

        //- Largest |slope| of a plateau at the lowest stress
        double maxPlateauSlope = 0.1;

        //- tau_y used for beta_tau above this many standard errors
        double yieldSignificance = 2;

        //- The divergence's fit from this phi on
        double divergenceFrom = 0;

        //- Degree of the master curves
        int masterDegree = 5;
    };


private:

    // Private Data

        studySeries series_;
        std::vector<herschelBulkley> fits_;
        jammingTransition transition_;
        std::unique_ptr<viscosityDivergence> divergence_;

        //- The phi_d used, and which estimator gave it
        estimate phiD_;
        phiDMethod phiDAsked_, phiDFrom_;

        std::unique_ptr<criticalExponents> exponents_;
        std::unique_ptr<scalingCollapse> collapse_;
        std::unique_ptr<clusterFraction> clusters_;


public:

    // Constructors

        //- Analyse a series
        studyAnalysis(const studySeries& series, const options& opts);

        //- Analyse a series with the default options
        explicit studyAnalysis(const studySeries& series);


    // Member Functions

        const studySeries& series() const
        {
            return series_;
        }

        //- Per curve of the series
        const std::vector<herschelBulkley>& herschelBulkleyFits() const
        {
            return fits_;
        }

        const jammingTransition& transition() const
        {
            return transition_;
        }

        const viscosityDivergence& divergence() const
        {
            return *divergence_;
        }

        //- Whether phi_d was found (and the exponents computed)
        bool found() const
        {
            return bool(exponents_);
        }

        //- The phi_d used (when found), 95 % interval
        const estimate& phiD() const
        {
            return phiD_;
        }

        //- Which estimator gave phi_d: curvature or divergence (when
        //  found)
        phiDMethod phiDFrom() const
        {
            return phiDFrom_;
        }

        //- "curvature" or "divergence"
        static const char* name(const phiDMethod m);

        //- Why phi_d was not found (empty when it was)
        std::string notFound() const;

        //- The exponents (when found)
        const criticalExponents& exponents() const;

        //- Whether both exponents were found (and the collapse made)
        bool collapsed() const
        {
            return bool(collapse_);
        }

        //- The collapse (when collapsed)
        const scalingCollapse& collapse() const;

        //- phi_d and the exponents (when collapsed), X divided by Dp
        scalingCollapse::scaling scaling(const double Dp = 1) const;

        //- C_max against phi; null when the table has no C_max
        const clusterFraction* clusters() const
        {
            return clusters_.get();
        }
};

} // End namespace suspensionAnalysis
} // End namespace Foam

#endif

// ************************************************************************* //
