/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::lbm::collisionModels::TRT

Description
    Two-relaxation-time collision (Ginzburg): symmetric moments relax at
    1/tau+ (tau+ = tau, the viscosity), antisymmetric ones at 1/tau- with
    the magic parameter Lambda = (tau+ - 1/2)(tau- - 1/2) held fixed.
    Lambda = 3/16 puts the halfway bounce-back wall exactly half a cell
    out for any viscosity (Poiseuille exact); Lambda = 1/4 is the most
    stable choice.

Usage
    \verbatim
    collision
    {
        type    TRT;
        magic   0.1875;     // Lambda, optional
    }
    \endverbatim

    \table
        Property | Description                         | Required | Default
        magic    | Lambda = (tau+ - 1/2)(tau- - 1/2)   | no       | 0.1875
    \endtable

SourceFiles
    TRT.C

\*---------------------------------------------------------------------------*/

#ifndef lbm_TRT_H
#define lbm_TRT_H

#include "collisionModel.H"

namespace Foam
{
namespace lbm
{
namespace collisionModels
{

class TRT
:
    public collisionModel
{
    //- The magic parameter Lambda
    const scalar magic_;

public:

    //- Runtime type information
    TypeName("TRT");

    explicit TRT(const dictionary& coeffs);

    virtual ~TRT() = default;

    scalar magic() const
    {
        return magic_;
    }

    virtual relaxationRates<scalar> rates(const scalar tau) const;

    virtual void print(Ostream& os, const scalar tau) const;
};

} // End namespace collisionModels
} // End namespace lbm
} // End namespace Foam

#endif

// ************************************************************************* //
