/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::lbm::collisionModels::BGK

Description
    Single-relaxation-time (Bhatnagar-Gross-Krook) collision: all moments
    relax at 1/tau. With halfway bounce-back the wall sits exactly half a
    cell out only at tau = 1/2 + sqrt(3)/4; elsewhere it moves with tau
    (Poiseuille slip (16 Lambda - 3) F/(24 nu), Lambda = (tau - 1/2)^2).

Usage
    \verbatim
    collision   BGK;
    \endverbatim

SourceFiles
    BGK.C

\*---------------------------------------------------------------------------*/

#ifndef lbm_BGK_H
#define lbm_BGK_H

#include "collisionModel.H"

namespace Foam
{
namespace lbm
{
namespace collisionModels
{

class BGK
:
    public collisionModel
{
public:

    //- Runtime type information
    TypeName("BGK");

    explicit BGK(const dictionary& coeffs);

    virtual ~BGK() = default;

    virtual relaxationRates<scalar> rates(const scalar tau) const;

    virtual void print(Ostream& os, const scalar tau) const;
};

} // End namespace collisionModels
} // End namespace lbm
} // End namespace Foam

#endif

// ************************************************************************* //
