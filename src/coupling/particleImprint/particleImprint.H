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
    cell sums its spheres in the same order whatever the number of threads,
    and the plane is cleared and normalised while it is in cache.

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
        int i0, a, b, i1;
        scalar dy;              //!< row centre y - sphere centre y
    };

    //- The part of one sphere in one lattice plane: its rows and the
    //  fractions of its cut cells (in row order) are stored in the plane's
    //  arrays, which its thread writes and reads front to back
    struct planePart
    {
        label particle;
        label slot;             //!< index of the part's force and torque
        int k;                  //!< unwrapped plane index
        scalar cx;              //!< sphere centre x
        scalar dz;              //!< plane centre z - sphere centre z
        label row0, row1;       //!< its rows [row0, row1) of the plane
        label cut0;             //!< its first cut fraction in the plane
    };

    //- One lattice plane: the sphere parts in it, in the spheres' order
    struct planeData
    {
        std::vector<planePart> parts;
        std::vector<rowSpan> rows;
        std::vector<scalar> cut;
        std::vector<scalar> x, y;   //!< scratch: offsets of a part's cut cells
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

        //- Rows (y + ny z) with solid in the last imprint: only these are
        //  cleared and normalised
        std::vector<char> rowUsed_;

        //- Statistics of the last imprint
        label nCovered_;
        scalar solidVolume_;


    // Private Member Functions

        //- Imprint all spheres
        template<class Real>
        void imprintAll
        (
            const vectorField& x,
            const scalarField& R,
            const vectorField& v,
            const vectorField& omega
        );

        //- The part of one sphere in its plane: rows and cut fractions
        //  appended to the plane's, sums of gamma and gamma u_s into the
        //  solid fields
        template<class Real>
        void imprintPlane
        (
            const vector& c,
            const scalar r,
            const vector& vp,
            const vector& wp,
            planePart& part,
            planeData& plane,
            Real* s
        );

        //- Clear the used rows of plane kk (before its imprint)
        template<class Real>
        void clearPlane(const int kk, Real* s);

        //- B and the mean solid velocity in the used rows of plane kk
        template<class Real>
        void normalisePlane
        (
            const int kk,
            Real* s,
            label& nCovered,
            scalar& volume
        ) const;

        //- The force and torque of a plane part from the cell forces
        template<class Real>
        void partForces(const planePart& part, const planeData& plane);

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
        //  (per step)
        void imprint
        (
            const vectorField& x,
            const scalarField& R,
            const vectorField& v,
            const vectorField& omega
        );

        //- Hydrodynamic force and torque (lattice units) on each sphere
        //  of the last imprint from the solver's last step
        void forces(vectorField& force, vectorField& torque);

        //- Cells with solid in the last imprint
        label nCovered() const { return nCovered_; }

        //- Covered fraction (sum over spheres, not clipped) of a cell by its
        //  padded index, in the last imprint
        scalar gammaSum(const std::ptrdiff_t index) const
        {
            return gammaSum_[index];
        }

        //- Total covered volume (cells) of the last imprint
        scalar solidVolume() const { return solidVolume_; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace coupling
} // End namespace Foam

#endif

// ************************************************************************* //
