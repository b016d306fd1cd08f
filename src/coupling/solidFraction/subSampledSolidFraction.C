/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "subSampledSolidFraction.H"
#include "inputChecks.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace coupling
{
namespace solidFractionModels
{
    defineTypeNameAndDebug(subSampled, 0);
    addToRunTimeSelectionTable(solidFractionModel, subSampled, dictionary);
}
}
}


Foam::coupling::solidFractionModels::subSampled::subSampled
(
    const dictionary& coeffs
)
:
    n_(inputChecks::getLabelOrDefault(coeffs, "n", 4, 1, 64))
{}


Foam::scalar Foam::coupling::solidFractionModels::subSampled::partialFraction
(
    const vector& d,
    const scalar R
) const
{
    const scalar h = 1.0/n_;
    const scalar R2 = R*R;
    label inside = 0;
    for (label k = 0; k < n_; ++k)
    {
        const scalar z = d.z() - 0.5 + (k + 0.5)*h;
        for (label j = 0; j < n_; ++j)
        {
            const scalar y = d.y() - 0.5 + (j + 0.5)*h;
            const scalar yz2 = y*y + z*z;
            for (label i = 0; i < n_; ++i)
            {
                const scalar x = d.x() - 0.5 + (i + 0.5)*h;
                inside += (x*x + yz2 <= R2);
            }
        }
    }
    return scalar(inside)/scalar(n_*n_*n_);
}


// ************************************************************************* //
