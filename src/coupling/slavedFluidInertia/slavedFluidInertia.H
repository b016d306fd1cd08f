/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::coupling::slavedFluidInertia

Description
    The inertia of the fluid that partially saturated cells slave to a
    sphere, taken in the step that accelerates the sphere rather than one
    lattice step late.

    In a covered cell the collision relaxes the fluid to the solid velocity
    at the rate B, and hands the momentum it takes to the sphere: the fluid
    inside a sphere moves with it, and when the sphere's velocity changes by
    dv in a lattice step, the next step's collision takes the momentum
    M dv to bring that fluid along (M = rho_f sum share B dx^3 over its
    cells, about the sphere's own mass when neutrally buoyant). Held over
    the DEM sub-steps of the following step, that force lags the motion by
    one lattice step. Where contacts change the velocity within about a
    lattice step (dense, frictional, persistent contacts: t_c ~ 1-3
    lattice steps) the lagging force, of about the sphere's own inertia,
    pumps energy into the contact oscillations: the run blows up.

    Here the DEM sub-steps of a lattice step integrate each sphere with that
    fluid's mass M and moment of inertia J = (2/3) rho_f sum share B |r|^2
    dx^5 added to its own, so it is accelerated together with the sphere;
    the momentum M dv and angular momentum J domega that this gives the
    slaved fluid are then returned with the next step's force and torque,
    when the collision takes them from the sphere. The long-run inertia is
    that of the lagged scheme (the sphere carries the fluid the collision
    slaves to it either way); only the lag is removed. Momentum is exactly
    conserved: fluid + particles + outstanding() is constant.

    The values of each particle (the outstanding momenta, the added
    inertia and the velocities at the step's start) are carried in the
    particle cloud (particleCloud::carriedScalars, carriedVectors), so
    that they stay with the particle when the DEM reorders its particles
    or, split between processes, sends it to another.

SourceFiles
    slavedFluidInertia.C

\*---------------------------------------------------------------------------*/

#ifndef coupling_slavedFluidInertia_H
#define coupling_slavedFluidInertia_H

#include "vectorField.H"
#include "scalarField.H"
#include "labelList.H"
#include "particleCloud.H"
#include "Istream.H"
#include "Ostream.H"
#include "UPtrList.H"

namespace Foam
{
namespace coupling
{

/*---------------------------------------------------------------------------*\
                     Class slavedFluidInertia Declaration
\*---------------------------------------------------------------------------*/

class slavedFluidInertia
{
    // Private Data

        //- Where the cloud carries this model's values (-1: not attached):
        //  the added mass and moment of inertia of this step (scalars
        //  M, J); the velocities at its start, and the momentum and
        //  angular momentum given to the slaved fluid in the last step,
        //  returned with the next step's force and torque (vectors v0,
        //  omega0, P, L)
        label scalars_;
        label vectors_;

        enum scalarSlot { M, J };
        enum vectorSlot { v0, omega0, P, L };

        scalarField& carried(dem::particleCloud& c, const scalarSlot s) const
        {
            return c.carriedScalars[scalars_ + s];
        }
        vectorField& carried(dem::particleCloud& c, const vectorSlot s) const
        {
            return c.carriedVectors[vectors_ + s];
        }
        const vectorField& carried
        (
            const dem::particleCloud& c,
            const vectorSlot s
        ) const
        {
            return c.carriedVectors[vectors_ + s];
        }


public:

    // Constructors

        slavedFluidInertia() : scalars_(-1), vectors_(-1) {}


    // Member Functions

        //- Keep this model's values with the particles of the cloud
        void attach(dem::particleCloud& c);

        //- Before the DEM sub-steps of a lattice step of dt, for the first
        //  nOwn particles of the cloud: the slaved fluid of each (volume
        //  sum share B in cells, moment sum share B r^2 in cells^3, as the
        //  imprint gives them), fluid density rhoF and cell size dx. Adds
        //  last step's outstanding momenta to force and torque (N, N m)
        //  and gives the added mass and moment of inertia of each
        void beforeParticles
        (
            dem::particleCloud& c,
            const label nOwn,
            const scalarField& volume,
            const scalarField& moment,
            const scalar rhoF,
            const scalar dx,
            const scalar dt,
            vectorField& force,
            vectorField& torque,
            scalarField& addedMass,
            scalarField& addedInertia
        ) const;

        //- After the DEM sub-steps: what the slaved fluid took, from the
        //  new velocities of the first nOwn particles
        void afterParticles(dem::particleCloud& c, const label nOwn) const;

        //- Momentum given to the slaved fluid by the first nOwn
        //  particles, not yet returned (kg m/s)
        vector outstanding(const dem::particleCloud& c, const label nOwn)
            const;

        //- Exact binary state of the first nOwn particles (restarts repeat
        //  the run bit for bit): by id for a cloud of every particle
        //  (ids 0 .. n-1), with the ids otherwise (a process's part)
        void write
        (
            Ostream& os,
            const dem::particleCloud& c,
            const label nOwn,
            const bool whole
        ) const;

        //- Read what write wrote into the first nOwn particles, by id
        void read(Istream& is, dem::particleCloud& c, const label nOwn) const;

        //- Join the processes' parts (written with their ids) into what
        //  write writes for a whole cloud
        static void join(const UPtrList<Istream>& parts, Ostream& os);
};


} // End namespace coupling
} // End namespace Foam

#endif

// ************************************************************************* //
