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

    For each sphere the cells within its reach, row by row with periodic
    images, get their covered fraction gamma_p from the selected
    solidFractionModel. Spheres are processed in parallel by z-slabs
    thicker than a sphere's reach, even slabs then odd ones, so that no two
    threads write one cell. Several spheres may share a cell: the cell takes
    gamma = min(1, sum_p gamma_p), the solid velocity
    sum_p gamma_p (v_p + omega_p x r) / sum_p gamma_p, and B(gamma, tau)
    (B = gamma, or Noble & Torczynski's gamma (tau - 1/2)/((1 - gamma) +
    (tau - 1/2))). Each sphere then receives the share gamma_p/sum gamma of
    the force of each of its cells, and the torque of that share about its
    centre. The sums run in a fixed order: the result does not depend on the
    number of threads, and a restarted run repeats it bit for bit.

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

    //- A covered cell of one sphere
    struct cellEntry
    {
        std::ptrdiff_t index;   //!< padded cell index
        scalar gamma;           //!< fraction covered by this sphere
        vector r;               //!< cell centre - sphere centre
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

        //- Cells of each sphere, in the order of the last imprint
        std::vector<std::vector<cellEntry>> cells_;

        //- Cells with a solid contribution in the last imprint
        std::vector<std::ptrdiff_t> touched_;

        //- Sum of the fractions per cell (padded index)
        std::vector<double> gammaSum_;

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

        //- Cells of one sphere: fractions, sums of gamma and gamma u_s;
        //  cells first touched are appended to newCells
        template<class Real>
        void imprintSphere
        (
            const vector& c,
            const scalar r,
            const vector& vp,
            const vector& wp,
            std::vector<cellEntry>& list,
            Real* s,
            std::vector<std::ptrdiff_t>& newCells
        );

        template<class Real>
        void gather(vectorField& force, vectorField& torque) const;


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
        scalar B(const scalar gamma) const;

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
        void forces(vectorField& force, vectorField& torque) const;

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
