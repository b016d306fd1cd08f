/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::dem::contactModels::hertzMindlin

Description
    Hertz normal force with Mindlin tangential stiffness and the damping of
    Tsuji et al. / Antypov & Elliott (as in LIGGGHTS 'hertz'), with the
    Cundall-Strack history of ContactModel:

        F_n = 4/3 E* sqrt(R*) delta^(3/2) - 2 sqrt(5/6) beta sqrt(S_n m*) v_n
        S_n = 2 E* sqrt(R* delta),  k_t = S_t = 8 G* sqrt(R* delta)
        gamma_t = 2 sqrt(5/6) beta sqrt(S_t m*)
        beta = -ln e / sqrt(pi^2 + ln^2 e)

    with 1/E* = (1 - nu_1^2)/E_1 + (1 - nu_2^2)/E_2,
    1/G* = 2 (2 - nu_1)(1 + nu_1)/E_1 + 2 (2 - nu_2)(1 + nu_2)/E_2,
    R* = R_1 R_2/(R_1 + R_2) (R for a wall), m* likewise.

    The Hertz contact time depends on the impact speed v:
    t_c = 2.87 (m*^2/(R* E*^2 v))^(1/5); the time step uses impactVelocity.

    A wall's 'contact' dictionary gives the wall material (E, nu; default
    that of the particles) and may override restitution, mu,
    rollingFriction.

Usage
    \verbatim
    contactModel
    {
        type            hertzMindlin;
        E               4.8e10;     // Young's modulus (Pa)
        nu              0.2;        // Poisson ratio
        restitution     0.9;
        mu              0.5;
        impactVelocity  1;          // m/s, for the contact time
        rollingFriction 0;
    }
    \endverbatim

    \table
        Property      | Description                     | Required | Default
        E             | Young's modulus (Pa)            | yes |
        nu            | Poisson ratio, [0, 0.5)         | yes |
        restitution   | restitution coefficient (0, 1]  | yes |
        mu            | friction coefficient            | yes |
        impactVelocity| impact speed for t_c (m/s)      | yes |
        rollingFriction | mu_r                          | no  | 0
        clipNormalForce | F_n = max(F_n, 0)             | no  | no
    \endtable

SourceFiles
    hertzMindlin.C

\*---------------------------------------------------------------------------*/

#ifndef contactModels_hertzMindlin_H
#define contactModels_hertzMindlin_H

#include "ContactModel.H"

namespace Foam
{
namespace dem
{
namespace contactLaws
{

/*---------------------------------------------------------------------------*\
                          Class hertzian Declaration
\*---------------------------------------------------------------------------*/

class hertzian
{
public:

    struct params
    {
        scalar Estar = 0;
        scalar Gstar = 0;
        //- 2 sqrt(5/6) beta
        scalar damp = 0;
        scalar restitution = 1;
        scalar mu = 0;
        scalar muRoll = 0;
        scalar impactVelocity = 1;
    };

    static const char* name() { return "hertzMindlin"; }

    explicit hertzian(const dictionary&) {}

    params read(const dictionary& modelDict, const dictionary* wallDict) const;

    inline void normal
    (
        const params& p,
        const scalar delta,
        const scalar meff,
        const scalar reff,
        const scalar vn,
        scalar& Fn,
        scalar& kt,
        scalar& gt
    ) const
    {
        const scalar a = std::sqrt(reff*delta);
        const scalar Sn = 2*p.Estar*a;
        kt = 8*p.Gstar*a;
        Fn = (2.0/3.0)*Sn*delta - p.damp*std::sqrt(Sn*meff)*vn;
        gt = p.damp*std::sqrt(kt*meff);
    }

    scalar contactTime
    (
        const params& p,
        const scalar meff,
        const scalar reff
    ) const;

    void print(Ostream& os, const params& p) const;
};

} // End namespace contactLaws


namespace contactModels
{

/*---------------------------------------------------------------------------*\
                        Class hertzMindlin Declaration
\*---------------------------------------------------------------------------*/

class hertzMindlin
:
    public ContactModel<contactLaws::hertzian>
{
public:

    //- Runtime type information
    TypeName("hertzMindlin");

    hertzMindlin(const dictionary& dict, const boxDomain& domain);

    virtual ~hertzMindlin() = default;
};

} // End namespace contactModels
} // End namespace dem
} // End namespace Foam

#endif

// ************************************************************************* //
