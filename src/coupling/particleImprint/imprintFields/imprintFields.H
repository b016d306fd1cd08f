/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::coupling::imprintFields

Description
    The fields and forces of the partially saturated cells imprint, from
    the cover of the spheres (sphereCover):
    - the sums per cell of gamma_p and gamma_p u_s over the spheres p that
      cover it, taken plane by plane in a per-thread buffer (in cache),
      u_s = v_p + omega_p x r;
    - the solid fields written from them, rows at a time, into the
      solver's lattice-wide fields or a plane buffer: gamma = min(1,
      sum gamma_p), the solid velocity sum gamma_p u_s / sum gamma_p and
      the weighting B(gamma) (B = gamma, or Noble & Torczynski's
      gamma (tau - 1/2)/((1 - gamma) + (tau - 1/2)));
    - after the fluid step, the force and torque of each sphere part:
      the share gamma_p/sum gamma of the force of each of its cells and the
      torque of that share about the sphere's centre; then each sphere
      sums its parts in plane order, so the result does not depend on the
      number of threads.

    The target precision Real (the solver's) is a template parameter of
    the writing and reading functions; the sums are in double.

SourceFiles
    imprintFields.C
    imprintFieldsTemplates.C

\*---------------------------------------------------------------------------*/

#ifndef coupling_imprintFields_H
#define coupling_imprintFields_H

#include "sphereCover.H"
#include <vector>

namespace Foam
{
namespace coupling
{

/*---------------------------------------------------------------------------*\
                        Class imprintFields Declaration
\*---------------------------------------------------------------------------*/

class imprintFields
{
public:

    //- Weighting of the solid fraction in the collision
    enum class weighting
    {
        fraction,           //!< B = gamma
        NobleTorczynski     //!< B = gamma (tau - 1/2)/((1 - gamma) + (tau - 1/2))
    };

    typedef sphereCover::rowSpan rowSpan;
    typedef sphereCover::planePart planePart;
    typedef sphereCover::planeData planeData;


private:

    // Private Data

        //- The lattice
        const lbm::latticeGrid grid_;

        //- Periodic in x (the rows wrap)
        const bool periodicX_;

        //- Weighting and the relaxation time it uses
        const weighting weighting_;
        const scalar tau_;

        //- Per thread: sums of gamma and gamma u_s (x, y, z) over one
        //  plane, nx ny each, zero between planes
        std::vector<std::vector<double>> planeSums_;

        //- Force and torque of each sphere part (sphereCover's slots)
        std::vector<vector> partForce_;
        std::vector<vector> partTorque_;

        //- The fluid of each part that the collision slaves to the solid
        //  in a step: sum over its cells of share B (cells), and of
        //  share B |r|^2 (cells^3, r from the sphere's centre)
        std::vector<scalar> partSlaved_;
        std::vector<scalar> partSlavedR2_;


public:

    // Constructors

        imprintFields
        (
            const lbm::latticeGrid& grid,
            const bool periodicX,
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

        //- Room for the sums of nThreads threads and nParts part forces
        void prepare(const int nThreads, const label nParts);

        //- Threads with plane sums
        int nThreads() const { return int(planeSums_.size()); }

        //- The plane sums of a thread
        double* sums(const int thread) { return planeSums_[thread].data(); }

        //- Cover plane kk of cover, adding every row of its parts to sums
        //  (addRow); called by the one thread that imprints the plane
        void coverPlane(sphereCover& cover, const int kk, double* sums) const;

        //- Add gamma and gamma u_s of one row of a part (its fractions
        //  gRow, the sphere's centre c, velocity vp and angular velocity
        //  wp) to the plane sums
        inline void addRow
        (
            const planePart& part,
            const rowSpan& row,
            const scalar* gRow,
            const vector& c,
            const vector& vp,
            const vector& wp,
            double* sums
        ) const;

        //- Write B, the mean solid velocity and the sum of the fractions
        //  (with Inverse its inverse, 1 where uncovered, which spares the
        //  force sums a division per cell) of a plane from its sums
        //  (which are left zero), row jj at s + rowStart(jj) (blocks
        //  stride apart) and GS + rowStart(jj): the rows with solid now,
        //  flagged in used (ny); with clear zeros in those flagged before
        //  and not now, otherwise the rows without solid are left as they
        //  are (the kernel does not read them). Adds the plane's covered
        //  cells and volume to nCovered and volume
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
        //  rowStart(r); and the fluid the collision slaved to it, from the
        //  cells' weightings B (indexed as F)
        template<bool Inverse, class Real, class RowStart>
        void partForces
        (
            const planePart& part,
            const planeData& plane,
            const Real* F,
            const std::ptrdiff_t stride,
            const double* GS,
            const Real* B,
            const RowStart& rowStart
        );

        //- Each sphere's force and torque from its parts, in plane order;
        //  with accumulate, added in that order onto the values given
        //  (the sums of the planes before, from another process)
        void sumParts
        (
            const std::vector<label>& partStart,
            vectorField& force,
            vectorField& torque,
            const bool accumulate = false
        ) const;

        //- Each sphere's slaved fluid from its parts, in plane order: the
        //  volume sum share B (cells) and the moment sum share B |r|^2
        //  (cells^3) of its covered cells in the last step; accumulate as
        //  for sumParts
        void sumSlaved
        (
            const std::vector<label>& partStart,
            scalarField& volume,
            scalarField& moment,
            const bool accumulate = false
        ) const;
};


} // End namespace coupling
} // End namespace Foam


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

inline void Foam::coupling::imprintFields::addRow
(
    const planePart& part,
    const rowSpan& row,
    const scalar* gRow,
    const vector& c,
    const vector& vp,
    const vector& wp,
    double* sums
) const
{
    const int nx = grid_.nx;
    const std::ptrdiff_t nxy = std::ptrdiff_t(nx)*grid_.ny;
    const scalar dz = part.dz, dy = row.dy;
    const scalar wy = wp.y(), wz = wp.z();
    const scalar usx = vp.x() + wp.y()*dz - wp.z()*dy;
    const scalar usy0 = vp.y() - wp.x()*dz;
    const scalar usz0 = vp.z() + wp.x()*dy;
    double* rowSums = sums + std::ptrdiff_t(row.jj)*nx;
    forRuns
    (
        row.i0, row.i1, nx, periodicX_,
        [&](const int lo, const int ii, const int len)
        {
            const scalar* __restrict__ gam = gRow + (lo - row.i0);
            double* __restrict__ G = rowSums + ii;
            double* __restrict__ X = G + nxy;
            double* __restrict__ Y = G + 2*nxy;
            double* __restrict__ Z = G + 3*nxy;
            const scalar rx0 = lo + 0.5 - c.x();
            // (4 lanes: runs of about 5 cells would leave 8-lane vectors
            // to the scalar remainder loop)
            #pragma omp simd simdlen(4)
            for (int m = 0; m < len; ++m)
            {
                const scalar gi = gam[m];
                const scalar rx = rx0 + m;
                G[m] += gi;
                X[m] += gi*usx;
                Y[m] += gi*(usy0 + wz*rx);
                Z[m] += gi*(usz0 - wy*rx);
            }
        }
    );
}



// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "imprintFieldsTemplates.C"
#endif

#endif

// ************************************************************************* //
