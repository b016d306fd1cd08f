/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "hertzMindlin.H"
#include "inputChecks.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace dem
{
namespace contactModels
{
    defineTypeNameAndDebug(hertzMindlin, 0);
    addToRunTimeSelectionTable(contactModel, hertzMindlin, dictionary);
}
}
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::dem::contactLaws::hertzian::params
Foam::dem::contactLaws::hertzian::read
(
    const dictionary& modelDict,
    const dictionary* wallDict
) const
{
    auto at = [&](const word& key) -> const dictionary&
    {
        return parameterDict(modelDict, wallDict, key);
    };

    // Particle material, and that of the other body (particle or wall)
    const scalar E1 = inputChecks::getPositive
    (
        modelDict, "E", "Young's modulus of the particles (Pa)"
    );
    const scalar nu1 = inputChecks::getScalar
    (
        modelDict, "nu", 0, 0.5 - SMALL, false, "Poisson's ratio"
    );
    scalar E2 = E1, nu2 = nu1;
    if (wallDict)
    {
        E2 = inputChecks::getScalarOrDefault
        (
            *wallDict, "E", E1, SMALL, GREAT, false,
            "Young's modulus of the wall (Pa)"
        );
        nu2 = inputChecks::getScalarOrDefault
        (
            *wallDict, "nu", nu1, 0, 0.5 - SMALL, false,
            "Poisson's ratio of the wall"
        );
    }

    params p;
    p.Estar = 1/((1 - nu1*nu1)/E1 + (1 - nu2*nu2)/E2);
    p.Gstar =
        1/(2*(2 - nu1)*(1 + nu1)/E1 + 2*(2 - nu2)*(1 + nu2)/E2);

    p.restitution = inputChecks::getScalar
    (
        at("restitution"), "restitution", 0, 1, true,
        "The coefficient of restitution, 0 < e <= 1"
    );
    p.damp = 2*std::sqrt(5.0/6.0)*dampingRatio(p.restitution);
    p.mu = inputChecks::getScalar
    (
        at("mu"), "mu", 0, GREAT, false, "The Coulomb friction coefficient"
    );
    p.muRoll = inputChecks::getScalarOrDefault
    (
        at("rollingFriction"), "rollingFriction", 0, 0, GREAT, false,
        "The rolling resistance coefficient mu_r (0: off)"
    );
    p.impactVelocity = inputChecks::getPositive
    (
        at("impactVelocity"), "impactVelocity",
        "The largest normal impact speed expected (m/s): it sets the Hertz"
        " contact time and so the time step"
    );
    return p;
}


Foam::scalar Foam::dem::contactLaws::hertzian::contactTime
(
    const params& p,
    const scalar meff,
    const scalar reff
) const
{
    return 2.87*std::pow
    (
        meff*meff/(reff*p.Estar*p.Estar*p.impactVelocity), 0.2
    );
}


void Foam::dem::contactLaws::hertzian::print
(
    Ostream& os,
    const params& p
) const
{
    os  << "E* " << p.Estar << " Pa, G* " << p.Gstar << " Pa, restitution "
        << p.restitution << ", mu " << p.mu << ", mu_r " << p.muRoll
        << ", impact velocity " << p.impactVelocity << " m/s";
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::dem::contactModels::hertzMindlin::hertzMindlin
(
    const dictionary& dict,
    const boxDomain& domain
)
:
    ContactModel<contactLaws::hertzian>(dict, domain)
{}


// ************************************************************************* //
