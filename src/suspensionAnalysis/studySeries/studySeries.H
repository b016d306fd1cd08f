/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::suspensionAnalysis::studySeries

Description
    The flow curves of one parameter set (eta_f, mu_p, D_p) of the study,
    one per solid fraction: the unit that phi_d and the exponents are
    measured on.

    read() takes the rows of one group of a results table whose status is
    ok and splits them by (mu, muP, Dmax): a group such as "viscosity"
    holds several fluid viscosities, each its own series, named after the
    group and the parameter that differs ("viscosity-eta_f0.206"). A
    group of one parameter set gives one series named after the group.

    Rows of the same phi and gammaDot (other packings: seeds) are averaged
    into one point. Its standard error is the larger of two: the scatter
    between the packings (their standard deviation over sqrt(n)) and the
    runs' own block errors combined (sqrt(sum err^2)/n). In a small box the
    first dominates in the dense regime, and a fit weighted by the block
    errors alone would take one packing's eta_r as exact; the second keeps
    two packings that agree by chance from claiming more than each run
    measured.

    Columns used: group phi gammaDot tau tau_err eta_r eta_r_err mu muP
    Dmax status, and C_max when present; any others are ignored.

SourceFiles
    studySeries.C

\*---------------------------------------------------------------------------*/

#ifndef suspensionAnalysis_studySeries_H
#define suspensionAnalysis_studySeries_H

#include "flowCurve.H"
#include "resultsTable.H"
#include <string>
#include <vector>

namespace Foam
{
namespace suspensionAnalysis
{

/*---------------------------------------------------------------------------*\
                         Class studySeries Declaration
\*---------------------------------------------------------------------------*/

class studySeries
{
    // Private Data

        std::string name_;
        std::string group_;

        //- Fluid viscosity eta_f (Pa s)
        double etaF_;

        //- Particle friction coefficient
        double muP_;

        //- Particle diameter Dmax (m)
        double Dp_;

        //- Flow curves in increasing phi
        std::vector<flowCurve> curves_;

        //- Rows of the group not ok (skipped)
        std::size_t skipped_;


public:

    // Constructors

        //- From flow curves (sorted here by phi, each by gammaDot, with
        //  the points of the same phi and gammaDot averaged)
        studySeries
        (
            const std::string& name,
            const std::string& group,
            const double etaF,
            const double muP,
            const double Dp,
            std::vector<flowCurve> curves,
            const std::size_t skipped = 0
        );


    // Static Functions

        //- The columns read() needs
        static const std::vector<std::string>& requiredColumns();

        //- The groups of a table, in order of first appearance
        static std::vector<std::string> groups(const resultsTable& table);

        //- The series of one group (throws on a bad cell or no ok row)
        static std::vector<studySeries> read
        (
            const resultsTable& table,
            const std::string& group
        );


    // Member Functions

        const std::string& name() const
        {
            return name_;
        }

        const std::string& group() const
        {
            return group_;
        }

        double etaF() const
        {
            return etaF_;
        }

        double muP() const
        {
            return muP_;
        }

        double Dp() const
        {
            return Dp_;
        }

        const std::vector<flowCurve>& curves() const
        {
            return curves_;
        }

        //- Number of points over all curves
        std::size_t nPoints() const;

        //- Number of points that average several packings
        std::size_t nAveraged() const;

        //- Rows of the group skipped (status not ok)
        std::size_t skipped() const
        {
            return skipped_;
        }
};

} // End namespace suspensionAnalysis
} // End namespace Foam

#endif

// ************************************************************************* //
