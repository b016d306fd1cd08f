/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "particleImprint.H"
#include <cmath>
#include <algorithm>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

namespace
{

//- i modulo n in [0, n)
inline int wrapIndex(const int i, const int n)
{
    const int m = i % n;
    return m < 0 ? m + n : m;
}

//- Call f(i, ii) for the unwrapped cells i in [lo, hi] of a row of n cells,
//  ii the wrapped index, in runs of consecutive addresses
template<class Func>
inline void forRun(int lo, const int hi, const int n, const bool periodic, Func f)
{
    while (lo <= hi)
    {
        const int ii = periodic ? wrapIndex(lo, n) : lo;
        const int len = std::min(hi - lo + 1, n - ii);
        const int shift = ii - lo;
        for (int i = lo; i < lo + len; ++i)
        {
            f(i, i + shift);
        }
        lo += len;
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class Real>
void Foam::coupling::particleImprint::clearPlane(const int kk, Real* s)
{
    const lbm::latticeGrid& g = solver_.grid();
    const std::ptrdiff_t bs = g.blockSize;
    for (int jj = 0; jj < g.ny; ++jj)
    {
        char& used = rowUsed_[jj + std::ptrdiff_t(g.ny)*kk];
        if (!used)
        {
            continue;
        }
        used = 0;
        const std::ptrdiff_t first = g.index(0, jj, kk);
        std::fill_n(gammaSum_.data() + first, g.nx, 0.0);
        for (int a = 0; a < 4; ++a)
        {
            std::fill_n(s + a*bs + first, g.nx, Real(0));
        }
    }
}


template<class Real>
void Foam::coupling::particleImprint::normalisePlane
(
    const int kk,
    Real* s,
    label& nCovered,
    scalar& volume
) const
{
    const lbm::latticeGrid& g = solver_.grid();
    const std::ptrdiff_t bs = g.blockSize;

    for (int jj = 0; jj < g.ny; ++jj)
    {
        if (!rowUsed_[jj + std::ptrdiff_t(g.ny)*kk])
        {
            continue;
        }
        const std::ptrdiff_t first = g.index(0, jj, kk);
        const double* __restrict__ G = gammaSum_.data() + first;
        Real* __restrict__ sB = s + first;
        Real* __restrict__ sx = s + bs + first;
        Real* __restrict__ sy = s + 2*bs + first;
        Real* __restrict__ sz = s + 3*bs + first;

        label n = 0;
        double vol = 0;
        #pragma omp simd reduction(+:n, vol)
        for (int i = 0; i < g.nx; ++i)
        {
            const double Gi = G[i];
            if (Gi > 0)
            {
                const double Gc = Gi < 1 ? Gi : 1;
                sB[i] = Real(B(Gc));
                sx[i] = Real(sx[i]/Gi);
                sy[i] = Real(sy[i]/Gi);
                sz[i] = Real(sz[i]/Gi);
                n += 1;
                vol += Gi;
            }
        }
        nCovered += n;
        volume += vol;
    }
}


template<class Real>
void Foam::coupling::particleImprint::imprintPlane
(
    const vector& c,
    const scalar r,
    const vector& vp,
    const vector& wp,
    planePart& part,
    planeData& plane,
    Real* s
)
{
    const lbm::latticeGrid& g = solver_.grid();
    const std::ptrdiff_t bs = g.blockSize;
    const int n[3] = {g.nx, g.ny, g.nz};
    const int k = part.k;
    const int kk = periodic_[2] ? wrapIndex(k, n[2]) : k;

    part.cx = c.x();
    const scalar dz = k + 0.5 - c.z();
    part.dz = dz;
    part.row0 = plane.rows.size();
    part.row1 = part.row0;
    part.cut0 = plane.cut.size();

    // Squared distances to the nearest and farthest points of the cells
    // add up per axis: rows and runs from the y and z parts
    const scalar R2 = r*r;
    const scalar ez = std::abs(dz);
    const scalar nz2 = ez > 0.5 ? sqr(ez - 0.5) : 0;
    const scalar fz2 = sqr(ez + 0.5);
    if (nz2 >= R2)
    {
        return;
    }
    std::vector<rowSpan>& rows = plane.rows;
    std::vector<scalar>& cutList = plane.cut;

    // gamma and gamma u_s into cells [lo, hi] of a row, gamma(i) in order;
    // u_s = v + omega x (rx, dy, dz)
    double* __restrict__ G = gammaSum_.data();
    Real* __restrict__ sx = s + bs;
    Real* __restrict__ sy = s + 2*bs;
    Real* __restrict__ sz = s + 3*bs;
    const scalar cx = c.x();
    auto addRun = [&]
    (
        const int lo,
        const int hi,
        const std::ptrdiff_t base,
        const scalar dy,
        auto gammaOf
    )
    {
        const scalar usx = vp.x() + wp.y()*dz - wp.z()*dy;
        const scalar usy0 = vp.y() - wp.x()*dz;
        const scalar usz0 = vp.z() + wp.x()*dy;
        const scalar wy = wp.y(), wz = wp.z();
        forRun
        (
            lo, hi, n[0], periodic_[0],
            [&](const int i, const int ii)
            {
                const scalar gi = gammaOf(i);
                if (gi > 0)
                {
                    const std::ptrdiff_t idx = base + ii;
                    const scalar rx = i + 0.5 - cx;
                    G[idx] += gi;
                    sx[idx] += Real(gi*usx);
                    sy[idx] += Real(gi*(usy0 + wz*rx));
                    sz[idx] += Real(gi*(usz0 - wy*rx));
                }
            }
        );
    };
    const scalar ry = std::sqrt(R2 - nz2);
    std::vector<scalar>& xCut = plane.x;
    std::vector<scalar>& yCut = plane.y;
    xCut.clear();
    yCut.clear();

    // 1. The rows: spans, fully covered runs imprinted, cut cells listed
    const int j0 = int(std::floor(c.y() - ry));
    const int j1 = int(std::floor(c.y() + ry));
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

        const std::ptrdiff_t base = g.index(0, jj, kk);
        rows.emplace_back();
        {
            // Member by member: a braced temporary is built on the stack
            // and copied with one wide load, which stalls store forwarding
            rowSpan& rs = rows.back();
            rs.base = base;
            rs.i0 = i0;
            rs.a = a;
            rs.b = b;
            rs.i1 = i1;
            rs.dy = dy;
        }
        rowUsed_[jj + std::ptrdiff_t(n[1])*kk] = 1;

        for (int i = i0; i < a; ++i)
        {
            xCut.push_back(i + 0.5 - c.x());
            yCut.push_back(dy);
        }
        for (int i = b + 1; i <= i1; ++i)
        {
            xCut.push_back(i + 0.5 - c.x());
            yCut.push_back(dy);
        }

        addRun(a, b, base, dy, [](const int) { return scalar(1); });
    }

    // 2. The cut cells' fractions, all at once, then imprinted
    const label first = cutList.size();
    cutList.resize(first + xCut.size());
    const scalar* gamma = cutList.data() + first;
    fraction_.planeFractions
    (
        xCut.data(), yCut.data(), xCut.size(), dz, r, cutList.data() + first
    );
    for (label q = part.row0; q < label(rows.size()); ++q)
    {
        const rowSpan& row = rows[q];
        auto next = [&](const int) { return *gamma++; };
        addRun(row.i0, row.a - 1, row.base, row.dy, next);
        addRun(row.b + 1, row.i1, row.base, row.dy, next);
    }
    part.row1 = rows.size();
}


template<class Real>
void Foam::coupling::particleImprint::imprintAll
(
    const vectorField& x,
    const scalarField& R,
    const vectorField& v,
    const vectorField& omega
)
{
    const lbm::latticeGrid& g = solver_.grid();
    const int nz = g.nz;
    const label nP = x.size();
    Real* s = static_cast<Real*>(solver_.solidData());

    // The planes each sphere overlaps, and its parts there
    planes_.resize(nz);
    for (planeData& pl : planes_)
    {
        pl.parts.clear();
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
            k1 = std::min(k1, nz - 1);
        }
        label q = partStart_[p];
        for (int k = k0; k <= k1; ++k, ++q)
        {
            const int kk = periodic_[2] ? wrapIndex(k, nz) : k;
            planes_[kk].parts.push_back({p, q, k, 0, 0, 0, 0, 0});
        }
        partStart_[p + 1] = q;
    }
    partForce_.resize(partStart_[nP]);
    partTorque_.resize(partStart_[nP]);

    // Each plane by one thread: cleared, imprinted sphere by sphere in
    // their order, normalised
    label nCovered = 0;
    scalar volume = 0;

    #pragma omp parallel for schedule(dynamic) reduction(+:nCovered, volume)
    for (int kk = 0; kk < nz; ++kk)
    {
        planeData& plane = planes_[kk];
        plane.rows.clear();
        plane.cut.clear();
        clearPlane<Real>(kk, s);
        for (planePart& part : plane.parts)
        {
            const label p = part.particle;
            imprintPlane<Real>(x[p], R[p], v[p], omega[p], part, plane, s);
        }
        normalisePlane<Real>(kk, s, nCovered, volume);
    }

    nCovered_ = nCovered;
    solidVolume_ = volume;
}


template<class Real>
void Foam::coupling::particleImprint::partForces
(
    const planePart& part,
    const planeData& plane
)
{
    const lbm::latticeGrid& g = solver_.grid();
    const std::ptrdiff_t bs = g.blockSize;
    const int nx = g.nx;
    const bool px = periodic_[0];
    const Real* __restrict__ F = static_cast<const Real*>(solver_.solidForceData());
    const double* __restrict__ G = gammaSum_.data();

    const scalar dz = part.dz, cx = part.cx;
    const scalar* cut = plane.cut.data() + part.cut0;
    const rowSpan* rows = plane.rows.data();
    vector fp(Zero), tp(Zero);

    // The kernel has streamed the whole lattice since it wrote these
    // forces: fetch all rows at once rather than miss row after row
    for (label r = part.row0; r < part.row1; ++r)
    {
        const rowSpan& row = rows[r];
        const int lo = px ? wrapIndex(row.i0, nx) : row.i0;
        const int hi = px ? wrapIndex(row.i1, nx) : row.i1;
        for (const int i : {lo, hi})
        {
            const std::ptrdiff_t idx = row.base + i;
            __builtin_prefetch(F + idx);
            __builtin_prefetch(F + bs + idx);
            __builtin_prefetch(F + 2*bs + idx);
            __builtin_prefetch(G + idx);
        }
    }

    for (label r = part.row0; r < part.row1; ++r)
    {
        const rowSpan& row = rows[r];
        const scalar dy = row.dy;
        auto take = [&](const int i, const int ii, const scalar gamma)
        {
            const std::ptrdiff_t idx = row.base + ii;
            const scalar share = gamma/G[idx];
            const vector fc(F[idx], F[bs + idx], F[2*bs + idx]);
            fp += share*fc;
            tp += share*(vector(i + 0.5 - cx, dy, dz) ^ fc);
        };
        auto takeCut = [&](const int i, const int ii)
        {
            const scalar gamma = *cut++;
            if (gamma > 0)
            {
                take(i, ii, gamma);
            }
        };

        forRun(row.i0, row.a - 1, nx, px, takeCut);
        forRun
        (
            row.a, row.b, nx, px,
            [&](const int i, const int ii) { take(i, ii, 1); }
        );
        forRun(row.b + 1, row.i1, nx, px, takeCut);
    }

    partForce_[part.slot] = fp;
    partTorque_[part.slot] = tp;
}


template<class Real>
void Foam::coupling::particleImprint::gather
(
    vectorField& force,
    vectorField& torque
)
{
    // Plane by plane, as imprinted, while the plane's cells are in cache;
    // then each sphere sums its parts in plane order
    const int nz = planes_.size();
    #pragma omp parallel for schedule(dynamic)
    for (int kk = 0; kk < nz; ++kk)
    {
        for (const planePart& part : planes_[kk].parts)
        {
            partForces<Real>(part, planes_[kk]);
        }
    }

    const label n = label(partStart_.size()) - 1;
    force.setSize(n);
    torque.setSize(n);

    #pragma omp parallel for schedule(static)
    for (label p = 0; p < n; ++p)
    {
        vector fp(Zero), tp(Zero);
        for (label q = partStart_[p]; q < partStart_[p + 1]; ++q)
        {
            fp += partForce_[q];
            tp += partTorque_[q];
        }
        force[p] = fp;
        torque[p] = tp;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::coupling::particleImprint::particleImprint
(
    lbm::lbmSolver& solver,
    const solidFractionModel& fraction,
    const weighting w,
    const scalar tau
)
:
    solver_(solver),
    fraction_(fraction),
    weighting_(w),
    tau_(tau),
    periodic_(solver.domain().periodic()),
    planes_(),
    partStart_(1, 0),
    partForce_(),
    partTorque_(),
    gammaSum_(),
    rowUsed_(std::size_t(solver.grid().ny)*solver.grid().nz, 0),
    nCovered_(0),
    solidVolume_(0)
{
    solver_.enableSolid();
    gammaSum_.assign(solver_.grid().blockSize, 0.0);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::coupling::particleImprint::imprint
(
    const vectorField& x,
    const scalarField& R,
    const vectorField& v,
    const vectorField& omega
)
{
    if (solver_.precision() == "single")
    {
        imprintAll<float>(x, R, v, omega);
    }
    else
    {
        imprintAll<double>(x, R, v, omega);
    }
}


void Foam::coupling::particleImprint::forces
(
    vectorField& force,
    vectorField& torque
)
{
    if (solver_.precision() == "single")
    {
        gather<float>(force, torque);
    }
    else
    {
        gather<double>(force, torque);
    }
}


// ************************************************************************* //
