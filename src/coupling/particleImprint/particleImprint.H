/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::coupling::particleImprint

Description
    Partially saturated cells from spheres: writes the per-cell weighting B
    of the solid fraction and the local solid velocity into the fluid
    solver's solid fields, and afterwards sums the cells' forces into the
    hydrodynamic force and torque of each sphere. Three parts do the work:
    - sphereCover: the geometry, the spheres cut into lattice planes and
      rows, with the fractions of the cells the surface cuts;
    - imprintFields: the sums of gamma and gamma u_s, the solid fields
      written from them, and the forces summed back;
    - ImprintPlanes<Real>: the adapter that does both inside the fluid's
      sweep by planes, with its per-thread buffers.

    Planes are imprinted in parallel, each by one thread, each sphere's
    part of it in the spheres' order: no two threads write one cell, every
    cell sums its spheres in the same order whatever the number of threads,
    and the forces are summed plane by plane in a fixed order, so a
    restarted run repeats the result bit for bit. Several spheres may
    share a cell: it takes gamma = min(1, sum_p gamma_p), the solid
    velocity sum_p gamma_p (v_p + omega_p x r)/sum_p gamma_p, and each
    sphere the share gamma_p/sum gamma of the cell's force.

    The geometry can be kept from an earlier step (imprintKept, for the
    coupling's solidFractionInterval): the spheres' cells and fractions
    stay where they were, and the solid velocity of each cell is that of
    the sphere as it is now, about its present centre (v + omega x r with
    r from the present centre, across the periodic wrap), and so is the
    torque summed back.

    The solver's precision is a type: New() asks the solver for its
    solidExchange<Real> and makes the ParticleImprint<Real> that fits.
    Everything here is in lattice units (cell size 1, time step 1).

SourceFiles
    particleImprint.C

\*---------------------------------------------------------------------------*/

#ifndef coupling_particleImprint_H
#define coupling_particleImprint_H

#include "sphereCover.H"
#include "imprintFields.H"
#include "lbmSolver.H"
#include "autoPtr.H"

namespace Foam
{
namespace coupling
{

/*---------------------------------------------------------------------------*\
                       Class particleImprint Declaration
\*---------------------------------------------------------------------------*/

class particleImprint
{
public:

    typedef imprintFields::weighting weighting;


protected:

    // Protected Data

        //- The geometry of the last imprint
        sphereCover cover_;

        //- The fields and forces
        imprintFields fields_;

        //- The last imprint was made by planes, during the sweep
        bool byPlanes_;

        //- Statistics of the last imprint
        label nCovered_;
        scalar solidVolume_;

        //- With a kept cover: each sphere's centre in the cover less its
        //  present centre (cells, nearest periodic image); empty otherwise
        vectorField shift_;


    // Protected Member Functions

        //- The directions in which the spheres' cells wrap: z if
        //  periodic (over the whole lattice), x and y if periodic and not
        //  split among processes
        static FixedList<bool, 3> wrapped(const lbm::latticeDomain& domain);

        //- nCovered_ and solidVolume_ from the planes', in plane order
        void sumPlaneStatistics();

        //- Imprint the spheres of the cover (assigned or kept)
        virtual void imprintCover(const bool byPlanes) = 0;

        //- With a kept cover: the torques about the present centres, from
        //  those about the cover's (T + shift x F)
        void shiftTorques(const vectorField& force, vectorField& torque) const;


public:

    // Constructors

        //- On the grid and periodic directions of solver (its block of
        //  planes in a decomposed lattice)
        particleImprint
        (
            const lbm::lbmSolver& solver,
            const solidFractionModel& fraction,
            const weighting w,
            const scalar tau
        );


    //- The imprint of the solver's precision; enables its solid fields
    static autoPtr<particleImprint> New
    (
        lbm::lbmSolver& solver,
        const solidFractionModel& fraction,
        const weighting w,
        const scalar tau
    );


    //- Destructor
    virtual ~particleImprint() = default;


    // Member Functions

        //- Imprint spheres: centres x (cell units, from the lower corner of
        //  the box), radii R, velocities v and angular velocities omega
        //  (per step). Into the solver's solid fields, or with byPlanes
        //  plane by plane during the solver's next step, each plane just
        //  before the kernel sweeps it and the forces of its cells taken
        //  just after, so that the solid fields stay in the sweeping
        //  thread's cache (the solver takes them from here until forces()
        //  is called). Both give the same results, bit for bit
        void imprint
        (
            const vectorField& x,
            const scalarField& R,
            const vectorField& v,
            const vectorField& omega,
            const bool byPlanes = false
        );

        //- Imprint the spheres of the last imprint, in its order, now at
        //  x with velocities v and omega, on the cells and fractions of
        //  that imprint (an approximation: the geometry is skipped). The
        //  solid velocity and the torques are taken about the present
        //  centres x. Not for a decomposed lattice (the torque about the
        //  present centre is taken of this block's sums only)
        void imprintKept
        (
            const vectorField& x,
            const vectorField& v,
            const vectorField& omega,
            const bool byPlanes = false
        );

        //- Compute the cover of spheres at x (cells) with radii R, as an
        //  imprint there would, without imprinting it: a restart that
        //  continues with a kept cover remakes it from the centres its
        //  state holds, bit for bit
        void remakeCover(const vectorField& x, const scalarField& R);

        //- The last imprint kept the cover of an earlier one
        bool kept() const { return cover_.kept(); }

        //- The spheres of the last cover, in its order (cells)
        const vectorField& coverCentres() const { return cover_.x(); }

        //- Hydrodynamic force and torque (lattice units) on each sphere
        //  of the last imprint from the solver's last step; with
        //  accumulate, its parts are added in plane order onto the values
        //  given
        virtual void forces
        (
            vectorField& force,
            vectorField& torque,
            const bool accumulate = false
        ) = 0;

        //- Mean seconds per thread spent imprinting and taking forces
        //  inside the kernel's sweeps since the last call
        virtual void sweepSeconds(double& imprinting, double& forces) = 0;

        //- The fluid that the collision of the last step slaved to each
        //  sphere (after forces()): the sum over its cells of its share
        //  of B, a volume (cells), and of share B |r|^2 (cells^3)
        void slavedFluid
        (
            scalarField& volume,
            scalarField& moment,
            const bool accumulate = false
        ) const
        {
            fields_.sumSlaved(cover_.partStart(), volume, moment, accumulate);
        }

        //- The weighting B of a covered fraction
        scalar B(const scalar gamma) const { return fields_.B(gamma); }

        //- Cells with solid in the last imprint (by planes: after forces)
        label nCovered() const { return nCovered_; }

        //- Total covered volume (cells) of the last imprint
        scalar solidVolume() const { return solidVolume_; }

        //- Sum over the spheres of the covered fractions of each cell (not
        //  clipped), x fastest, then y, then z; by planes, once the step
        //  of that imprint is taken
        void coveredFractions(scalarField& gamma) const
        {
            cover_.coveredFractions(gamma);
        }

        //- The same for the cell (x, y, z)
        scalar coveredFraction(const int x, const int y, const int z) const
        {
            return cover_.coveredFraction(x, y, z);
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace coupling
} // End namespace Foam

#endif

// ************************************************************************* //
