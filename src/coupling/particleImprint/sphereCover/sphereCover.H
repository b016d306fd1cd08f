/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::coupling::sphereCover

Description
    The geometry of the partially saturated cells imprint: which cells of
    the lattice each sphere covers, and by how much. Each sphere is cut
    into its lattice planes (one part per plane it overlaps) and each part
    into rows. In a row, the cells whose farthest corner is inside the
    sphere form one interval of fully covered cells (fraction 1, no model
    call); only the cells the surface cuts get their fraction from the
    selected solidFractionModel, all cut cells of a part in one call.

    A plane's parts are kept in the spheres' order and covered by one
    thread (coverPlane), which then hands each row's fractions to the
    caller in that order: every cell sees its spheres in the same order
    whatever the number of threads. The planes keep the rows and fractions
    of the last cover, from which the covered fraction of any cell can be
    read back exactly (the same sums, in the same order).

    A cover can be kept (keep): the next covers hand the stored rows and
    fractions again, with new velocities, and skip the geometry. The
    coupling's solidFractionInterval uses this to recompute the geometry
    only every few lattice steps, an approximation.

    Lattice units: cell size 1, centres from the lower corner of the box.

SourceFiles
    sphereCover.C
    sphereCoverTemplates.C

\*---------------------------------------------------------------------------*/

#ifndef coupling_sphereCover_H
#define coupling_sphereCover_H

#include "solidFractionModel.H"
#include "kernelTypes.H"
#include "vectorField.H"
#include "scalarField.H"
#include "FixedList.H"
#include <vector>

namespace Foam
{
namespace coupling
{

/*---------------------------------------------------------------------------*\
                         Class sphereCover Declaration
\*---------------------------------------------------------------------------*/

class sphereCover
{
public:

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


private:

    // Private Data

        //- The lattice
        const lbm::latticeGrid grid_;

        //- Periodic directions
        const FixedList<bool, 3> periodic_;

        //- The grid's first plane in the whole lattice, and the whole
        //  lattice's planes: the spheres' z and their parts' plane index k
        //  are the whole lattice's (its periodic wrap too), so that a
        //  block of planes covers its cells as the whole lattice does
        const int zOffset_;
        const int nzWhole_;

        //- Covered fraction method
        const solidFractionModel& fraction_;

        //- The spheres of the last assign
        vectorField x_, v_, omega_;
        scalarField R_;

        //- The planes of the last cover
        std::vector<planeData> planes_;

        //- Sphere p owns the part slots [partStart_[p], partStart_[p + 1]),
        //  one per plane it overlaps
        std::vector<label> partStart_;

        //- The planes hand the stored geometry again (keep)
        bool kept_;


    // Private Member Functions

        //- The rows of a part (spans and fully covered runs) appended to
        //  the plane's, its cut cells' centres listed in the plane's
        //  scratch; returns the number of cut cells, and the cells of the
        //  rows in nCells
        label listRows
        (
            const vector& c,
            const scalar r,
            planePart& part,
            planeData& plane,
            label& nCells
        );

        //- The fractions of a part's nCut cut cells, in the plane's scratch
        void cutFractions
        (
            const scalar r,
            const planePart& part,
            planeData& plane,
            const label nCut
        ) const;

        //- Each row's fractions in cell order into the plane's gamma, and
        //  rowFunc(part, row, fractions of the row) after each row
        template<class RowFunc>
        void fillRows
        (
            const planePart& part,
            planeData& plane,
            const label nCells,
            RowFunc& rowFunc
        ) const;


public:

    // Constructors

        //- On grid, the planes [zOffset, zOffset + grid.nz) of a lattice
        //  of nzWhole planes (0 and grid.nz if nzWhole is 0)
        sphereCover
        (
            const lbm::latticeGrid& grid,
            const FixedList<bool, 3>& periodic,
            const solidFractionModel& fraction,
            const int zOffset = 0,
            const int nzWhole = 0
        );


    // Member Functions

        // The spheres

            //- Take the spheres (centres, radii, velocities, angular
            //  velocities per step) and assign their parts to the planes
            //  and their force slots; the planes are covered afterwards
            void assign
            (
                const vectorField& x,
                const scalarField& R,
                const vectorField& v,
                const vectorField& omega
            );

            //- Keep the geometry of the last cover (the spheres where
            //  assign put them) with new velocities, in the same order:
            //  coverPlane then hands each plane's stored rows and
            //  fractions again, until the next assign
            void keep(const vectorField& v, const vectorField& omega);

            //- The geometry is the one of an earlier step (keep)
            bool kept() const { return kept_; }

            const vectorField& x() const { return x_; }
            const scalarField& R() const { return R_; }
            const vectorField& v() const { return v_; }
            const vectorField& omega() const { return omega_; }

            //- Part slots: sphere p has [partStart()[p], partStart()[p + 1])
            const std::vector<label>& partStart() const { return partStart_; }

            label nParts() const { return partStart_.back(); }


        // Covering

            //- Cover the parts of plane kk (one thread per plane): each
            //  part's rows and cell fractions, and after each row
            //  rowFunc(part, row, fractions of its cells i0 .. i1)
            template<class RowFunc>
            void coverPlane(const int kk, RowFunc rowFunc);

            //- The planes of the last cover
            planeData& plane(const int kk) { return planes_[kk]; }
            const planeData& plane(const int kk) const { return planes_[kk]; }
            int nPlanes() const { return int(planes_.size()); }

            const lbm::latticeGrid& grid() const { return grid_; }
            bool periodic(const direction d) const { return periodic_[d]; }

            //- The whole lattice's planes (z of the spheres wraps on them)
            int nzWhole() const { return nzWhole_; }


        // The covered fraction (valid once every plane is covered)

            //- Sum over the spheres of the covered fractions of each
            //  interior cell (not clipped), x fastest, then y, then z
            void coveredFractions(scalarField& gamma) const;

            //- The same for one cell
            scalar coveredFraction(const int x, const int y, const int z)
                const;
};


// * * * * * * * * * * * * * * * Helper Functions * * * * * * * * * * * * * //

//- i modulo n in [0, n)
inline int wrapIndex(const int i, const int n)
{
    const int m = i % n;
    return m < 0 ? m + n : m;
}

//- Call f(lo, ii, len) for the runs of consecutive addresses that the
//  unwrapped cells [lo, hi] of a row of n cells fall into: the run's first
//  unwrapped cell lo, its wrapped index ii and its length
template<class Func>
inline void forRuns(int lo, const int hi, const int n, const bool periodic, Func f)
{
    while (lo <= hi)
    {
        const int ii = periodic ? wrapIndex(lo, n) : lo;
        const int len = (hi - lo + 1 < n - ii) ? hi - lo + 1 : n - ii;
        f(lo, ii, len);
        lo += len;
    }
}


} // End namespace coupling
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "sphereCoverTemplates.C"
#endif

#endif

// ************************************************************************* //
