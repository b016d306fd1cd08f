/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::dem::extraForces

Description
    Forces that another module adds to the particles at every DEM step,
    with the contact forces and from the same positions and velocities:
    forces too stiff to be held over the sub-steps of a host step (the
    coupling's lubrication: ~1/gap). The particle module knows nothing of
    what they are.

SourceFiles
    extraForces.H

\*---------------------------------------------------------------------------*/

#ifndef dem_extraForces_H
#define dem_extraForces_H

#include "particleCloud.H"

namespace Foam
{
namespace dem
{

/*---------------------------------------------------------------------------*\
                         Class extraForces Declaration
\*---------------------------------------------------------------------------*/

class extraForces
{
public:

    virtual ~extraForces() = default;

    //- Add forces (N) and torques (N m) on the particles of cloud, in its
    //  current order, to f and torque. The first nOwned are this
    //  process's own, the rest ghost copies (particles split between
    //  processes): what acts on a ghost is its owner's to add, and sums
    //  such as a wall's force take the own particles only
    virtual void add
    (
        const particleCloud& cloud,
        const label nOwned,
        vectorField& f,
        vectorField& torque
    ) = 0;
};


} // End namespace dem
} // End namespace Foam

#endif

// ************************************************************************* //
