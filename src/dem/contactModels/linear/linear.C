/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "linear.H"
#include "inputChecks.H"
#include "addToRunTimeSelectionTable.H"
#include "mathematicalConstants.H"
#include "OStringStream.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace dem
{
namespace contactModels
{
    defineTypeNameAndDebug(linear, 0);
    addToRunTimeSelectionTable(contactModel, linear, dictionary);
}
}
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::dem::contactLaws::linearSpringDashpot::params
Foam::dem::contactLaws::linearSpringDashpot::read
(
    const dictionary& modelDict,
    const dictionary* wallDict
) const
{
    auto at = [&](const word& key) -> const dictionary&
    {
        return parameterDict(modelDict, wallDict, key);
    };

    params p;
    p.kn = inputChecks::getPositive
    (
        at("kn"), "kn", "The normal contact stiffness (N/m)"
    );
    p.kt = inputChecks::getScalarOrDefault
    (
        at("kt"), "kt", 2.0/7.0*p.kn, 0, GREAT, false,
        "The tangential stiffness (N/m); 2/7 kn matches the periods"
    );

    // The damping: exactly one way, from the wall if it gives one
    const wordList ways({"restitution", "dampingRatio", "gammaN"});
    const dictionary* dd = &modelDict;
    if (wallDict)
    {
        for (const word& w : ways)
        {
            if (wallDict->found(w, keyType::LITERAL))
            {
                dd = wallDict;
            }
        }
    }
    wordList given;
    for (const word& w : ways)
    {
        if (dd->found(w, keyType::LITERAL))
        {
            given.append(w);
        }
    }
    if (given.size() != 1)
    {
        OStringStream os;
        os  << "Give exactly one of restitution (e in (0, 1]), dampingRatio"
            << " (zeta in [0, 1)) or gammaN (1/s, c_n = gammaN m_eff); found "
            << given;
        inputChecks::fatal
        (
            *dd, given.size() ? given[1] : word("restitution"), os.str()
        );
    }
    p.damping = given[0];

    if (p.damping == "restitution")
    {
        p.dampingValue = inputChecks::getScalar
        (
            *dd, "restitution", 0, 1, true,
            "The coefficient of restitution, 0 < e <= 1"
        );
        p.dampSqrt = 2*dampingRatio(p.dampingValue)*std::sqrt(p.kn);
    }
    else if (p.damping == "dampingRatio")
    {
        p.dampingValue = inputChecks::getScalar
        (
            *dd, "dampingRatio", 0, 1 - SMALL, false,
            "The damping ratio c_n/(2 sqrt(k_n m_eff)), 0 <= zeta < 1"
        );
        p.dampSqrt = 2*p.dampingValue*std::sqrt(p.kn);
    }
    else
    {
        p.dampingValue = inputChecks::getScalar
        (
            *dd, "gammaN", 0, GREAT, false,
            "The mass-scaled normal damping (1/s): c_n = gammaN m_eff"
        );
        p.dampMass = p.dampingValue;
    }

    p.gtRatio = inputChecks::getScalarOrDefault
    (
        at("tangentialDamping"), "tangentialDamping", 0.5, 0, GREAT, false,
        "gamma_t/c_n, the tangential over the normal damping coefficient"
    );
    p.mu = inputChecks::getScalar
    (
        at("mu"), "mu", 0, GREAT, false, "The Coulomb friction coefficient"
    );
    p.muRoll = inputChecks::getScalarOrDefault
    (
        at("rollingFriction"), "rollingFriction", 0, 0, GREAT, false,
        "The rolling resistance coefficient mu_r (0: off)"
    );
    return p;
}


Foam::scalar Foam::dem::contactLaws::linearSpringDashpot::contactTime
(
    const params& p,
    const scalar meff,
    const scalar
) const
{
    const scalar cn = p.dampSqrt*std::sqrt(meff) + p.dampMass*meff;
    const scalar w2 = p.kn/meff - sqr(cn/(2*meff));
    if (!(w2 > 0))
    {
        FatalErrorInFunction
            << "Overdamped contact (c_n = " << cn << " N s/m >= 2 sqrt(k_n"
            << " m_eff) for m_eff = " << meff << " kg): no rebound, no"
            << " contact time. Lower the damping (gammaN)" << exit(FatalError);
    }
    return constant::mathematical::pi/std::sqrt(w2);
}


void Foam::dem::contactLaws::linearSpringDashpot::print
(
    Ostream& os,
    const params& p
) const
{
    os  << "kn " << p.kn << " N/m, kt " << p.kt << " N/m, ";
    if (p.damping == "restitution")
    {
        os  << "restitution " << p.dampingValue << " (zeta "
            << dampingRatio(p.dampingValue) << ")";
    }
    else if (p.damping == "dampingRatio")
    {
        os  << "zeta " << p.dampingValue;
    }
    else
    {
        os  << "gammaN " << p.dampingValue << " 1/s (c_n = gammaN m_eff)";
    }
    os  << ", gamma_t/c_n " << p.gtRatio << ", mu " << p.mu
        << ", mu_r " << p.muRoll;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::dem::contactModels::linear::linear
(
    const dictionary& dict,
    const boxDomain& domain
)
:
    ContactModel<contactLaws::linearSpringDashpot>(dict, domain)
{}


// ************************************************************************* //
