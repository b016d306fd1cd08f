/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "TRT.H"
#include "addToRunTimeSelectionTable.H"
#include "inputChecks.H"

namespace Foam
{
namespace lbm
{
namespace collisionModels
{
    defineTypeNameAndDebug(TRT, 0);
    addToRunTimeSelectionTable(collisionModel, TRT, dictionary);
}
}
}


Foam::lbm::collisionModels::TRT::TRT(const dictionary& coeffs)
:
    collisionModel(coeffs),
    magic_
    (
        inputChecks::getScalarOrDefault
        (
            coeffs, "magic", 3.0/16.0, 0, GREAT, true,
            "Lambda = (tau+ - 1/2)(tau- - 1/2): 3/16 (exact walls),"
            " 1/4 (most stable)"
        )
    )
{}


Foam::lbm::relaxationRates<Foam::scalar>
Foam::lbm::collisionModels::TRT::rates(const scalar tau) const
{
    const scalar tauMinus = 0.5 + magic_/(tau - 0.5);
    return {1/tau, 1/tauMinus};
}


void Foam::lbm::collisionModels::TRT::print
(
    Ostream& os,
    const scalar tau
) const
{
    os  << "    collision TRT: Lambda = " << magic_
        << ", tau+ = " << tau << ", tau- = " << 0.5 + magic_/(tau - 0.5)
        << nl;
}


// ************************************************************************* //
