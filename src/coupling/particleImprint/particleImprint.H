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
    hydrodynamic force and torque of each sphere.

    Each sphere is cut into its lattice planes and rows. In each row the
    cells whose farthest corner is inside the sphere form one interval of
    fully covered cells (gamma_p = 1, no model call); only the cells the
    surface cuts get their fraction from the selected solidFractionModel.
    Planes are imprinted in parallel, each by one thread, each sphere's
    part of it in the spheres' order: no two threads write one cell, every
    cell sums its spheres in the same order whatever the number of threads.
    A plane's sums are taken in its thread's plane-sized buffer (in cache),
    then written once into the solver's fields, rows at a time.

    Several spheres may share a cell: the cell takes gamma = min(1, sum_p
    gamma_p), the solid velocity sum_p gamma_p (v_p + omega_p x r) / sum_p
    gamma_p, and B(gamma, tau) (B = gamma, or Noble & Torczynski's
    gamma (tau - 1/2)/((1 - gamma) + (tau - 1/2))). Each sphere then
    receives the share gamma_p/sum gamma of the force of each of its cells
    and the torque of that share about its centre, summed plane by plane in
    a fixed order: the result does not depend on the number of threads, and
    a restarted run repeats it bit for bit.

    Everything here is in lattice units (cell size 1, time step 1).

SourceFiles
    particleImprint.C

\*---------------------------------------------------------------------------*/

#ifndef coupling_particleImprint_H
#define coupling_particleImprint_H

#include "solidFractionModel.H"
#include "lbmSolver.H"
#include "vectorField.H"
#include "scalarField.H"
#include <vector>

namespace Foam
{
namespace coupling
{

/*---------------------------------------------------------------------------*\
                       Class particleImprint Declaration
\*---------------------------------------------------------------------------*/

class particleImprint
:
    public lbm::solidPlaneSource
{
public:

    //- Weighting of the solid fraction in the collision
    enum class weighting
    {
        fraction,           //!< B = gamma
        NobleTorczynski     //!< B = gamma (tau - 1/2)/((1 - gamma) + (tau - 1/2))
    };


private:

    //- The cells of one sphere in one lattice row: [i0, i1] overlap the
    //  sphere, [a, b] of them are fully covered (unwrapped x indices)
    struct rowSpan
    {
        std::ptrdiff_t base;    //!< padded index of x = 0 of the row
        int jj;                 //!< row in the plane (wrapped y index)
        int i0, a, b, i1;
        scalar dy;              //!< row centre y - sphere centre y
    };

    //- The part of one sphere in one lattice plane: its rows and the
    //  fractions of their cells [i0, i1] (row after row) are stored in the
    //  plane's arrays, which its thread writes and reads front to back
    struct planePart
    {
        label particle;
        label slot;             //!< index of the part's force and torque
        int k;                  //!< unwrapped plane index
        scalar cx;              //!< sphere centre x
        scalar dz;              //!< plane centre z - sphere centre z
        label row0, row1;       //!< its rows [row0, row1) of the plane
        label gamma0;           //!< its first cell fraction in the plane
    };

    //- One lattice plane: the sphere parts in it, in the spheres' order
    struct planeData
    {
        std::vector<planePart> parts;
        std::vector<rowSpan> rows;
        std::vector<scalar> gamma;      //!< fractions of the rows' cells
        std::vector<char> rowHit;       //!< rows (jj) with solid now
        std::vector<scalar> x, y, cut;  //!< scratch: a part's cut cells
        label nCovered = 0;             //!< covered cells (by planes)
        scalar volume = 0;              //!< sum of fractions (by planes)
    };


    // Private Data

        //- The fluid solver (its grid and solid fields)
        lbm::lbmSolver& solver_;

        //- Covered fraction method
        const solidFractionModel& fraction_;

        //- Weighting and the relaxation time it uses
        const weighting weighting_;
        const scalar tau_;

        //- Periodic directions
        const FixedList<bool, 3> periodic_;

        //- The planes of the last imprint
        std::vector<planeData> planes_;

        //- Force and torque of each sphere part: sphere p owns the slots
        //  [partStart_[p], partStart_[p + 1]), one per plane it overlaps
        std::vector<label> partStart_;
        std::vector<vector> partForce_;
        std::vector<vector> partTorque_;

        //- Sum of the fractions per cell (padded index)
        std::vector<double> gammaSum_;

        //- Per thread: sums of gamma and gamma u_s (x, y, z) over one
        //  plane, nx ny each, zero between planes
        std::vector<std::vector<double>> planeSums_;

        //- Imprint by planes during the kernel's sweep
        bool byPlanes_;

        //- Whether gammaSum_ and the solver's solid fields hold the last
        //  imprint (not so after an imprint by planes, until asked for)
        bool fieldsCurrent_;

        //- The spheres of the last imprint
        vectorField x_, v_, omega_;
        scalarField R_;

        //- Per thread: the solid fields of its plane (7 arrays of nx ny in
        //  the solver precision, see lbm::solidPlaneSource) and the
        //  inverse of the sum of the fractions (nx ny, 1 where uncovered)
        std::vector<std::vector<double>> planeFields_;
        std::vector<std::vector<double>> planeGamma_;

        //- Per thread: the rows of its plane with solid (ny)
        std::vector<std::vector<char>> planeRows_;

        //- Per thread: seconds in beginPlane and endPlane (8 apart)
        std::vector<double> sweepSeconds_;

        //- The solver runs in single precision
        const bool single_;

        //- Statistics of the last imprint
        label nCovered_;
        scalar solidVolume_;


    // Private Member Functions

        //- Imprint the spheres of x_, R_, v_, omega_ into the solver's
        //  solid fields
        template<class Real>
        void imprintAll();

        //- The part of one sphere in its plane: rows and cell fractions
        //  appended to the plane's, gamma and gamma u_s added to the
        //  plane's sums
        void imprintPlane
        (
            const vector& c,
            const scalar r,
            const vector& vp,
            const vector& wp,
            planePart& part,
            planeData& plane,
            double* sums
        );

        //- The planes each sphere overlaps, its parts there and their
        //  force slots
        void assignParts(const vectorField& x, const scalarField& R);

        //- Imprint the parts of a plane into sums
        void imprintParts(planeData& plane, double* sums);

        //- Write B, the mean solid velocity and the sum of the fractions
        //  (with Inverse its inverse, 1 where uncovered, which spares the
        //  force sums a division per cell) of a plane from its sums
        //  (which are left zero), row jj at
        //  s + rowStart(jj) (blocks stride apart) and GS + rowStart(jj):
        //  the rows with solid now, flagged in used (ny); with clear
        //  zeros in those flagged before and not now, otherwise the rows
        //  without solid are left as they are (the kernel does not read
        //  them)
        template<bool Inverse, class Real, class RowStart>
        void writePlane
        (
            planeData& plane,
            double* sums,
            Real* s,
            const std::ptrdiff_t stride,
            double* GS,
            const RowStart& rowStart,
            char* used,
            const bool clear,
            label& nCovered,
            scalar& volume
        ) const;

        //- The force and torque of a plane part from the cell forces F
        //  (blocks stride apart) and sums of fractions GS (with Inverse
        //  their inverses, as writePlane<true> writes them), row r at
        //  rowStart(r)
        template<bool Inverse, class Real, class RowStart>
        void partForces
        (
            const planePart& part,
            const planeData& plane,
            const Real* F,
            const std::ptrdiff_t stride,
            const double* GS,
            const RowStart& rowStart
        );

        //- nCovered_ and solidVolume_ from the planes'
        void sumPlaneStatistics();

        //- Each sphere's force and torque from its parts
        void sumParts(vectorField& force, vectorField& torque) const;

        //- beginPlane and endPlane in the solver precision
        template<class Real>
        void* beginPlaneT(const int z, const char*& solidRows);

        template<class Real>
        void endPlaneT(const int z);

        //- Bring gammaSum_ and the solver's solid fields up to date
        void makeFieldsCurrent();

        template<class Real>
        void gather(vectorField& force, vectorField& torque);


public:

    // Constructors

        particleImprint
        (
            lbm::lbmSolver& solver,
            const solidFractionModel& fraction,
            const weighting w,
            const scalar tau
        );


    // Member Functions

        //- The weighting B of a covered fraction
        scalar B(const scalar gamma) const
        {
            if (weighting_ == weighting::fraction)
            {
                return gamma;
            }
            const scalar t = tau_ - 0.5;
            return gamma*t/((1 - gamma) + t);
        }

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

        //- Hydrodynamic force and torque (lattice units) on each sphere
        //  of the last imprint from the solver's last step
        void forces(vectorField& force, vectorField& torque);

        //- Cells with solid in the last imprint (by planes: after forces)
        label nCovered() const { return nCovered_; }

        //- Covered fraction (sum over spheres, not clipped) of a cell by its
        //  padded index, in the last imprint
        scalar gammaSum(const std::ptrdiff_t index) const
        {
            if (!fieldsCurrent_)
            {
                const_cast<particleImprint&>(*this).makeFieldsCurrent();
            }
            return gammaSum_[index];
        }

        //- Mean seconds per thread spent imprinting and taking forces
        //  inside the kernel's sweeps since the last call
        void sweepSeconds(double& imprinting, double& forces);


        // lbm::solidPlaneSource

            virtual void* beginPlane(const int z, const char*& solidRows);
            virtual void endPlane(const int z);

        //- Total covered volume (cells) of the last imprint
        scalar solidVolume() const { return solidVolume_; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace coupling
} // End namespace Foam

#endif

// ************************************************************************* //
