/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::dem::contactModels::linear

Description
    Linear spring-dashpot normal force with the Cundall-Strack tangential
    spring (ContactModel): F_n = k_n delta - c_n v_n, with the damping
    coefficient of a pair of effective mass m_eff = m_i m_j/(m_i + m_j)
    (m_i for a wall) given by one of

    - restitution e: c_n = 2 zeta sqrt(k_n m_eff), zeta = -ln e /
      sqrt(pi^2 + ln^2 e): the same e for every pair size (unclipped);
    - dampingRatio zeta: the same, with zeta given;
    - gammaN (1/s): c_n = gammaN m_eff, the mass-scaled damping of LAMMPS
      gran/hooke and LIGGGHTS hooke/stiffness (e then depends on m_eff).

    Tangential: k_t (default 2/7 k_n, which gives the tangential and normal
    oscillations of a sticking contact the same period) and
    gamma_t = tangentialDamping * c_n.

    Contact time t_c = pi / sqrt(k_n/m_eff - (c_n/(2 m_eff))^2).

Usage
    \verbatim
    contactModel
    {
        type            linear;
        kn              1000;       // N/m
        kt              285.714;    // N/m (default 2/7 kn)
        restitution     0.7;        // or dampingRatio 0.1; or gammaN 1e5;
        tangentialDamping 0.5;      // gamma_t/c_n (default 0.5)
        mu              0.5;        // Coulomb friction coefficient
        rollingFriction 0;          // mu_r (default 0: off)
        clipNormalForce no;         // default no
    }
    \endverbatim

    \table
        Property    | Description                         | Required | Default
        kn          | normal stiffness (N/m)              | yes |
        kt          | tangential stiffness (N/m)          | no  | 2/7 kn
        restitution | restitution coefficient, (0, 1]     | one of three |
        dampingRatio| damping ratio zeta, [0, 1)          | one of three |
        gammaN      | mass-scaled damping (1/s)           | one of three |
        tangentialDamping | gamma_t/c_n                   | no  | 0.5
        mu          | friction coefficient                | yes |
        rollingFriction | rolling resistance mu_r         | no  | 0
        clipNormalForce | F_n = max(F_n, 0)               | no  | no
    \endtable

SourceFiles
    linear.C

\*---------------------------------------------------------------------------*/

#ifndef contactModels_linear_H
#define contactModels_linear_H

#include "ContactModel.H"

namespace Foam
{
namespace dem
{
namespace contactLaws
{

/*---------------------------------------------------------------------------*\
                    Class linearSpringDashpot Declaration
\*---------------------------------------------------------------------------*/

class linearSpringDashpot
{
public:

    struct params
    {
        scalar kn = 0;
        scalar kt = 0;
        //- c_n = dampSqrt sqrt(m_eff) + dampMass m_eff
        scalar dampSqrt = 0;
        scalar dampMass = 0;
        scalar gtRatio = 0;
        scalar mu = 0;
        scalar muRoll = 0;
        //- How the damping was given (for print and export)
        word damping;
        scalar dampingValue = 0;
    };

    static const char* name() { return "linear"; }

    explicit linearSpringDashpot(const dictionary&) {}

    //- Parameters from the model dictionary and wall overrides
    params read(const dictionary& modelDict, const dictionary* wallDict) const;

    inline void normal
    (
        const params& p,
        const scalar delta,
        const scalar meff,
        const scalar,
        const scalar vn,
        scalar& Fn,
        scalar& kt,
        scalar& gt
    ) const
    {
        // The square root only for damping by restitution or ratio
        const scalar cn =
            (p.dampSqrt != 0 ? p.dampSqrt*std::sqrt(meff) : p.dampMass*meff);
        Fn = p.kn*delta - cn*vn;
        kt = p.kt;
        gt = p.gtRatio*cn;
    }

    scalar contactTime(const params& p, const scalar meff, const scalar) const;

    void print(Ostream& os, const params& p) const;
};

} // End namespace contactLaws


namespace contactModels
{

/*---------------------------------------------------------------------------*\
                           Class linear Declaration
\*---------------------------------------------------------------------------*/

class linear
:
    public ContactModel<contactLaws::linearSpringDashpot>
{
public:

    //- Runtime type information
    TypeName("linear");

    linear(const dictionary& dict, const boxDomain& domain);

    virtual ~linear() = default;
};

} // End namespace contactModels
} // End namespace dem
} // End namespace Foam

#endif

// ************************************************************************* //
