/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "sphereCover.H"
#include "error.H"
#include <cmath>
#include <algorithm>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

namespace
{

//- Cells listed at once by listCut
constexpr int cutBlock = 4;

//- The centres x = i + 1/2 - cx, y of the cells i0 .. i0 + n - 1 into x
//  and y, as whole blocks of cutBlock cells (x and y have room for them)
inline void listCut
(
    const int i0,
    const int n,
    const Foam::scalar cx,
    const Foam::scalar dy,
    Foam::scalar* __restrict__ x,
    Foam::scalar* __restrict__ y
)
{
    for (int m0 = 0; m0 < n; m0 += cutBlock)
    {
        for (int m = m0; m < m0 + cutBlock; ++m)
        {
            x[m] = (i0 + m) + 0.5 - cx;
            y[m] = dy;
        }
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::label Foam::coupling::sphereCover::listRows
(
    const vector& c,
    const scalar r,
    planePart& part,
    planeData& plane,
    label& nCells
)
{
    const lbm::latticeGrid& g = grid_;
    const int n[3] = {g.nx, g.ny, g.nz};
    const int k = part.k;
    const int kk = (periodic_[2] ? wrapIndex(k, nzWhole_) : k) - zOffset_;

    part.cx = c.x();
    const scalar dz = k + 0.5 - c.z();
    part.dz = dz;
    part.row0 = plane.rows.size();
    part.row1 = part.row0;
    part.gamma0 = plane.gamma.size();
    nCells = 0;

    // Squared distances to the nearest and farthest points of the cells
    // add up per axis: rows and runs from the y and z parts
    const scalar R2 = r*r;
    const scalar ez = std::abs(dz);
    const scalar nz2 = ez > 0.5 ? sqr(ez - 0.5) : 0;
    const scalar fz2 = sqr(ez + 0.5);
    if (nz2 >= R2)
    {
        return -1;
    }
    std::vector<rowSpan>& rows = plane.rows;

    const scalar ry = std::sqrt(R2 - nz2);
    const int j0 = int(std::floor(c.y() - ry));
    const int j1 = int(std::floor(c.y() + ry));

    // Room for every cell of the part's bounding rectangle
    const label batch = fraction_.batch();
    const std::size_t bound =
        std::size_t(j1 - j0 + 1)*std::size_t(2*std::ceil(r) + 2)
      + batch + cutBlock;
    if (plane.x.size() < bound)
    {
        plane.x.resize(bound);
        plane.y.resize(bound);
        plane.cut.resize(bound);
    }
    scalar* __restrict__ xCut = plane.x.data();
    scalar* __restrict__ yCut = plane.y.data();
    label nCut = 0;

    for (int j = j0; j <= j1; ++j)
    {
        if (!periodic_[1] && (j < 0 || j >= n[1]))
        {
            continue;
        }
        const int jj = periodic_[1] ? wrapIndex(j, n[1]) : j;

        const scalar dy = j + 0.5 - c.y();
        const scalar ey = std::abs(dy);
        const scalar near2 = (ey > 0.5 ? sqr(ey - 0.5) : 0) + nz2;
        if (near2 >= R2)
        {
            continue;
        }

        // Cells overlapping the sphere, and those inside it
        const scalar qo = std::sqrt(R2 - near2);
        int i0 = int(std::floor(c.x() - qo));
        int i1 = int(std::floor(c.x() + qo));
        int a = i1 + 1, b = i1;
        const scalar far2 = sqr(ey + 0.5) + fz2;
        if (far2 < R2)
        {
            const scalar qi = std::sqrt(R2 - far2);
            const int ai = int(std::ceil(c.x() - qi));
            const int bi = int(std::floor(c.x() + qi)) - 1;
            if (ai <= bi)
            {
                a = ai;
                b = bi;
            }
        }
        if (!periodic_[0])
        {
            i0 = std::max(i0, 0);
            i1 = std::min(i1, n[0] - 1);
            if (i0 > i1)
            {
                continue;
            }
            a = std::max(a, i0);
            b = std::min(b, i1);
            if (a > b)
            {
                a = i1 + 1;
                b = i1;
            }
        }

        rows.emplace_back();
        {
            // Member by member: a braced temporary is built on the stack
            // and copied with one wide load, which stalls store forwarding
            rowSpan& rs = rows.back();
            rs.base = g.index(0, jj, kk);
            rs.jj = jj;
            rs.i0 = i0;
            rs.a = a;
            rs.b = b;
            rs.i1 = i1;
            rs.dy = dy;
        }
        plane.rowHit[jj] = 1;
        nCells += i1 - i0 + 1;

        // The cut cells at both ends, usually a few: listed as whole
        // blocks of cutBlock (the lists have room), so that the loops run
        // a fixed count instead of mispredicting their exits row after row
        listCut(i0, a - i0, c.x(), dy, xCut + nCut, yCut + nCut);
        nCut += a - i0;
        listCut(b + 1, i1 - b, c.x(), dy, xCut + nCut, yCut + nCut);
        nCut += i1 - b;
    }
    part.row1 = rows.size();

    return nCut;
}


void Foam::coupling::sphereCover::cutFractions
(
    const scalar r,
    const planePart& part,
    planeData& plane,
    const label nCut
) const
{
    // All at once; the list padded with copies of its last cell to the
    // model's batch
    scalar* __restrict__ xCut = plane.x.data();
    scalar* __restrict__ yCut = plane.y.data();
    const label batch = fraction_.batch();
    const label nPadded = (nCut + batch - 1)/batch*batch;
    for (label m = nCut; m < nPadded; ++m)
    {
        xCut[m] = xCut[nCut - 1];
        yCut[m] = yCut[nCut - 1];
    }
    fraction_.planeFractions
    (
        xCut, yCut, nPadded, part.dz, r, plane.cut.data()
    );
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::coupling::sphereCover::sphereCover
(
    const lbm::latticeGrid& grid,
    const FixedList<bool, 3>& periodic,
    const solidFractionModel& fraction,
    const int zOffset,
    const int nzWhole
)
:
    grid_(grid),
    periodic_(periodic),
    zOffset_(zOffset),
    nzWhole_(nzWhole > 0 ? nzWhole : grid.nz),
    fraction_(fraction),
    x_(),
    v_(),
    omega_(),
    R_(),
    planes_(),
    partStart_(1, 0),
    kept_(false)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::coupling::sphereCover::assign
(
    const vectorField& x,
    const scalarField& R,
    const vectorField& v,
    const vectorField& omega
)
{
    x_ = x;
    R_ = R;
    v_ = v;
    omega_ = omega;
    kept_ = false;

    const int nz = grid_.nz;
    const label nP = x.size();

    planes_.resize(nz);
    for (planeData& pl : planes_)
    {
        pl.parts.clear();
        pl.rowHit.resize(grid_.ny, 0);
    }
    partStart_.resize(nP + 1);
    partStart_[0] = 0;
    for (label p = 0; p < nP; ++p)
    {
        int k0 = int(std::floor(x[p].z() - R[p]));
        int k1 = int(std::floor(x[p].z() + R[p]));
        if (!periodic_[2])
        {
            k0 = std::max(k0, 0);
            k1 = std::min(k1, nzWhole_ - 1);
        }
        label q = partStart_[p];
        for (int k = k0; k <= k1; ++k)
        {
            const int kk =
                (periodic_[2] ? wrapIndex(k, nzWhole_) : k) - zOffset_;
            if (kk >= 0 && kk < nz)
            {
                planes_[kk].parts.push_back({p, q, k, 0, 0, 0, 0, 0});
                ++q;
            }
        }
        partStart_[p + 1] = q;
    }
}


void Foam::coupling::sphereCover::keep
(
    const vectorField& v,
    const vectorField& omega
)
{
    if (v.size() != x_.size() || omega.size() != x_.size())
    {
        FatalErrorInFunction
            << "Velocities of " << v.size() << " spheres for a cover of "
            << x_.size() << abort(FatalError);
    }
    v_ = v;
    omega_ = omega;
    kept_ = true;
}


void Foam::coupling::sphereCover::coveredFractions(scalarField& gamma) const
{
    const lbm::latticeGrid& g = grid_;
    gamma.setSize(label(g.nx)*g.ny*g.nz);
    gamma = 0;

    // Part after part in each plane: each cell adds its spheres' fractions
    // in the order of the imprint's sums, so the bits are the same
    for (std::size_t kk = 0; kk < planes_.size(); ++kk)
    {
        const planeData& plane = planes_[kk];
        scalar* planeGamma = gamma.data() + std::ptrdiff_t(g.nx)*g.ny*kk;
        for (const planePart& part : plane.parts)
        {
            const scalar* gRow = plane.gamma.data() + part.gamma0;
            for (label q = part.row0; q < part.row1; ++q)
            {
                const rowSpan& row = plane.rows[q];
                scalar* G = planeGamma + std::ptrdiff_t(g.nx)*row.jj;
                for (int i = row.i0; i <= row.i1; ++i)
                {
                    G[periodic_[0] ? wrapIndex(i, g.nx) : i] += *gRow++;
                }
            }
        }
    }
}


Foam::scalar Foam::coupling::sphereCover::coveredFraction
(
    const int x,
    const int y,
    const int z
) const
{
    scalar G = 0;
    if (z < 0 || z >= int(planes_.size()))
    {
        return G;
    }
    const planeData& plane = planes_[z];
    for (const planePart& part : plane.parts)
    {
        const scalar* gRow = plane.gamma.data() + part.gamma0;
        for (label q = part.row0; q < part.row1; ++q)
        {
            const rowSpan& row = plane.rows[q];
            if (row.jj == y)
            {
                for (int i = row.i0; i <= row.i1; ++i)
                {
                    if ((periodic_[0] ? wrapIndex(i, grid_.nx) : i) == x)
                    {
                        G += gRow[i - row.i0];
                    }
                }
            }
            gRow += row.i1 - row.i0 + 1;
        }
    }
    return G;
}


// ************************************************************************* //
