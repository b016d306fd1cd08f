/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "BGK.H"
#include "addToRunTimeSelectionTable.H"

namespace Foam
{
namespace lbm
{
namespace collisionModels
{
    defineTypeNameAndDebug(BGK, 0);
    addToRunTimeSelectionTable(collisionModel, BGK, dictionary);
}
}
}


Foam::lbm::collisionModels::BGK::BGK(const dictionary& coeffs)
:
    collisionModel(coeffs)
{}


Foam::lbm::relaxationRates<Foam::scalar>
Foam::lbm::collisionModels::BGK::rates(const scalar tau) const
{
    return {1/tau, 1/tau};
}


void Foam::lbm::collisionModels::BGK::print
(
    Ostream& os,
    const scalar tau
) const
{
    os  << "    collision BGK: omega = " << 1/tau
        << "  (Lambda = " << sqr(tau - 0.5) << ")" << nl;
}


// ************************************************************************* //
