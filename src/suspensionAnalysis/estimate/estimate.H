/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::suspensionAnalysis::estimate

Description
    A value with its interval [low, high]; the estimator that makes one
    says which confidence level the interval has.

\*---------------------------------------------------------------------------*/

#ifndef suspensionAnalysis_estimate_H
#define suspensionAnalysis_estimate_H

namespace Foam
{
namespace suspensionAnalysis
{

/*---------------------------------------------------------------------------*\
                          Struct estimate Declaration
\*---------------------------------------------------------------------------*/

struct estimate
{
    double value = 0;
    double low = 0;
    double high = 0;

    //- Whether x lies in [low, high]
    bool contains(const double x) const
    {
        return x >= low && x <= high;
    }

    //- Half the width of the interval
    double halfWidth() const
    {
        return 0.5*(high - low);
    }
};

} // End namespace suspensionAnalysis
} // End namespace Foam

#endif

// ************************************************************************* //
