/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::lbm::solidExchange

Description
    What a particle coupling exchanges with a solver of precision Real
    through partially saturated cells: the lattice-wide solid fields it
    writes, the force on the solid it reads back, the rows with solid, and
    the plane-by-plane source it may hand to the kernel instead. The
    precision is part of the type: a coupling asks the solver for the
    exchange of its precision (lbmSolver::solidExchangeOf<Real>()), so no
    untyped buffer crosses between the two.

    Layouts (padded grid, latticeGrid::index; blocks of blockSize values):
    solidFieldData() holds B, u_x, u_y, u_z (4 blocks), solidForceData() the force
    of the fluid on the solid in each covered cell in the last step
    (3 blocks, valid where B > 0 in the rows flagged with solid), and
    solidRows() one flag per row y + ny z.

\*---------------------------------------------------------------------------*/

#ifndef lbm_solidExchange_H
#define lbm_solidExchange_H

#include "solidPlaneSource.H"

namespace Foam
{
namespace lbm
{

/*---------------------------------------------------------------------------*\
                        Class solidExchange Declaration
\*---------------------------------------------------------------------------*/

template<class Real>
class solidExchange
{
public:

    virtual ~solidExchange() = default;

    //- The solid fields B, u_x, u_y, u_z (lattice units): 4 blocks, all
    //  zero after enableSolid()
    virtual Real* solidFieldData() = 0;

    //- The force of the fluid on the solid in each covered cell during the
    //  last step: 3 blocks (x, y, z)
    virtual Real* solidForceData() = 0;

    //- Per row (y + ny z), whether it has solid: rows flagged 0 take the
    //  plain collision, their solid fields unread; all flagged 1 after
    //  enableSolid()
    virtual char* solidRows() = 0;

    //- Take the solid fields plane by plane from source during the
    //  kernel's sweep, instead of from solidFieldData() (nullptr: from
    //  solidFieldData() again); the source must outlive its use
    virtual void setSolidPlanes(solidPlaneSource<Real>* source) = 0;
};


} // End namespace lbm
} // End namespace Foam

#endif

// ************************************************************************* //
