/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "particleImprint.H"
#include <cmath>
#include <algorithm>
#include <omp.h>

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
        const int len = std::min(hi - lo + 1, n - ii);
        f(lo, ii, len);
        lo += len;
    }
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<bool Inverse, class Real, class RowStart>
void Foam::coupling::particleImprint::writePlane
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
) const
{
    const lbm::latticeGrid& g = solver_.grid();
    const int nx = g.nx;
    const std::ptrdiff_t nxy = std::ptrdiff_t(nx)*g.ny;

    for (int jj = 0; jj < g.ny; ++jj)
    {
        const std::ptrdiff_t first = rowStart(jj);
        double* __restrict__ G = GS + first;
        Real* __restrict__ sB = s + first;
        Real* __restrict__ sx = s + stride + first;
        Real* __restrict__ sy = s + 2*stride + first;
        Real* __restrict__ sz = s + 3*stride + first;

        if (!plane.rowHit[jj])
        {
            if (clear && used[jj])
            {
                std::fill_n(G, nx, 0.0);
                std::fill_n(sB, nx, Real(0));
                std::fill_n(sx, nx, Real(0));
                std::fill_n(sy, nx, Real(0));
                std::fill_n(sz, nx, Real(0));
            }
            used[jj] = 0;
            continue;
        }
        plane.rowHit[jj] = 0;
        used[jj] = 1;

        double* __restrict__ S = sums + std::ptrdiff_t(jj)*nx;
        double* __restrict__ X = S + nxy;
        double* __restrict__ Y = S + 2*nxy;
        double* __restrict__ Z = S + 3*nxy;

        label n = 0;
        double vol = 0;
        #pragma omp simd reduction(+:n, vol)
        for (int i = 0; i < nx; ++i)
        {
            // Uncovered cells have zero sums and get zeros
            const double Gi = S[i];
            const bool covered = Gi > 0;
            const double inv = 1/(covered ? Gi : 1.0);
            const double Gc = Gi < 1 ? Gi : 1;
            G[i] = Inverse ? inv : Gi;
            sB[i] = Real(B(Gc));
            sx[i] = Real(X[i]*inv);
            sy[i] = Real(Y[i]*inv);
            sz[i] = Real(Z[i]*inv);
            n += covered ? 1 : 0;
            vol += Gi;
            S[i] = 0;
            X[i] = 0;
            Y[i] = 0;
            Z[i] = 0;
        }
        nCovered += n;
        volume += vol;
    }
}


void Foam::coupling::particleImprint::imprintPlane
(
    const vector& c,
    const scalar r,
    const vector& vp,
    const vector& wp,
    planePart& part,
    planeData& plane,
    double* sums
)
{
    const lbm::latticeGrid& g = solver_.grid();
    const int n[3] = {g.nx, g.ny, g.nz};
    const std::ptrdiff_t nxy = std::ptrdiff_t(n[0])*n[1];
    const int k = part.k;
    const int kk = periodic_[2] ? wrapIndex(k, n[2]) : k;

    part.cx = c.x();
    const scalar dz = k + 0.5 - c.z();
    part.dz = dz;
    part.row0 = plane.rows.size();
    part.row1 = part.row0;
    part.gamma0 = plane.gamma.size();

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
    label nCells = 0;

    // 1. The rows: spans and fully covered runs, cut cells listed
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

    // 2. The cut cells' fractions, all at once; the list padded with
    //    copies of its last cell to the model's batch
    const label nPadded = (nCut + batch - 1)/batch*batch;
    for (label m = nCut; m < nPadded; ++m)
    {
        xCut[m] = xCut[nCut - 1];
        yCut[m] = yCut[nCut - 1];
    }
    fraction_.planeFractions(xCut, yCut, nPadded, dz, r, plane.cut.data());

    // 3. Each row's fractions in cell order, and gamma and gamma u_s,
    //    u_s = v + omega x (rx, dy, dz), added to the plane's sums
    plane.gamma.resize(part.gamma0 + nCells);
    scalar* __restrict__ gRow = plane.gamma.data() + part.gamma0;
    const scalar* __restrict__ cut = plane.cut.data();
    const scalar wy = wp.y(), wz = wp.z();
    for (label q = part.row0; q < part.row1; ++q)
    {
        const rowSpan& row = rows[q];
        scalar* __restrict__ gm = gRow;
        for (int i = row.i0; i < row.a; ++i)
        {
            *gm++ = *cut++;
        }
        for (int i = row.a; i <= row.b; ++i)
        {
            *gm++ = 1;
        }
        for (int i = row.b + 1; i <= row.i1; ++i)
        {
            *gm++ = *cut++;
        }

        const scalar dy = row.dy;
        const scalar usx = vp.x() + wp.y()*dz - wp.z()*dy;
        const scalar usy0 = vp.y() - wp.x()*dz;
        const scalar usz0 = vp.z() + wp.x()*dy;
        double* rowSums = sums + std::ptrdiff_t(row.jj)*n[0];
        forRuns
        (
            row.i0, row.i1, n[0], periodic_[0],
            [&](const int lo, const int ii, const int len)
            {
                const scalar* __restrict__ gam = gRow + (lo - row.i0);
                double* __restrict__ G = rowSums + ii;
                double* __restrict__ X = G + nxy;
                double* __restrict__ Y = G + 2*nxy;
                double* __restrict__ Z = G + 3*nxy;
                const scalar rx0 = lo + 0.5 - c.x();
                // (4 lanes: runs of about 5 cells would leave 8-lane
                // vectors to the scalar remainder loop)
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
        gRow = gm;
    }
}


void Foam::coupling::particleImprint::assignParts
(
    const vectorField& x,
    const scalarField& R
)
{
    const lbm::latticeGrid& g = solver_.grid();
    const int nz = g.nz;
    const label nP = x.size();

    planes_.resize(nz);
    for (planeData& pl : planes_)
    {
        pl.parts.clear();
        pl.rowHit.resize(g.ny, 0);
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

    const std::size_t nSums = 4*std::size_t(g.nx)*g.ny;
    planeSums_.resize(std::max(int(planeSums_.size()), omp_get_max_threads()));
    for (std::vector<double>& ps : planeSums_)
    {
        ps.resize(nSums, 0.0);
    }
}


void Foam::coupling::particleImprint::imprintParts
(
    planeData& plane,
    double* sums
)
{
    plane.rows.clear();
    plane.gamma.clear();
    for (planePart& part : plane.parts)
    {
        const label p = part.particle;
        imprintPlane(x_[p], R_[p], v_[p], omega_[p], part, plane, sums);
    }
}


template<class Real>
void Foam::coupling::particleImprint::imprintAll()
{
    const lbm::latticeGrid& g = solver_.grid();
    const int nz = g.nz;
    Real* s = static_cast<Real*>(solver_.solidData());
    assignParts(x_, R_);

    // Each plane by one thread: imprinted sphere by sphere in their order,
    // then written
    #pragma omp parallel for schedule(dynamic)
    for (int kk = 0; kk < nz; ++kk)
    {
        planeData& plane = planes_[kk];
        double* sums = planeSums_[omp_get_thread_num()].data();
        imprintParts(plane, sums);
        plane.nCovered = 0;
        plane.volume = 0;
        writePlane<false, Real>
        (
            plane, sums, s, g.blockSize, gammaSum_.data(),
            [&](const int jj) { return g.index(0, jj, kk); },
            solver_.solidRows() + std::ptrdiff_t(g.ny)*kk, true,
            plane.nCovered, plane.volume
        );
    }
    sumPlaneStatistics();
    fieldsCurrent_ = true;
}


void Foam::coupling::particleImprint::sumPlaneStatistics()
{
    // In plane order: the same whatever the number of threads
    nCovered_ = 0;
    solidVolume_ = 0;
    for (const planeData& plane : planes_)
    {
        nCovered_ += plane.nCovered;
        solidVolume_ += plane.volume;
    }
}


template<bool Inverse, class Real, class RowStart>
void Foam::coupling::particleImprint::partForces
(
    const planePart& part,
    const planeData& plane,
    const Real* F,
    const std::ptrdiff_t bs,
    const double* GS,
    const RowStart& rowStart
)
{
    const int nx = solver_.grid().nx;
    const bool px = periodic_[0];

    const scalar dz = part.dz, cx = part.cx;
    const scalar* gRow = plane.gamma.data() + part.gamma0;
    const rowSpan* rows = plane.rows.data();
    vector fp(Zero), tp(Zero);

    // Per row the sums of the shares of the cell forces f and of rx f;
    // the torque (rx, dy, dz) x f follows with the row's dy and dz
    for (label r = part.row0; r < part.row1; ++r)
    {
        const rowSpan& row = rows[r];
        double sfx = 0, sfy = 0, sfz = 0, srfy = 0, srfz = 0;
        forRuns
        (
            row.i0, row.i1, nx, px,
            [&](const int lo, const int ii, const int len)
            {
                const scalar* __restrict__ gam = gRow + (lo - row.i0);
                const std::ptrdiff_t idx = rowStart(row) + ii;
                const double* __restrict__ G = GS + idx;
                const Real* __restrict__ Fx = F + idx;
                const Real* __restrict__ Fy = F + bs + idx;
                const Real* __restrict__ Fz = F + 2*bs + idx;
                const scalar rx0 = lo + 0.5 - cx;
                // (runs are short: a vector reduction costs more than it
                // saves)
                for (int m = 0; m < len; ++m)
                {
                    // gamma_p > 0 implies a positive sum; its inverse
                    // is the one writePlane takes (the same rounding)
                    const double Gm = G[m];
                    const double inv = Inverse ? Gm : 1/(Gm > 0 ? Gm : 1.0);
                    const double share = gam[m]*inv;
                    const double fx = share*Fx[m];
                    const double fy = share*Fy[m];
                    const double fz = share*Fz[m];
                    const double rx = rx0 + m;
                    sfx += fx;
                    sfy += fy;
                    sfz += fz;
                    srfy += rx*fy;
                    srfz += rx*fz;
                }
            }
        );
        gRow += row.i1 - row.i0 + 1;

        const scalar dy = row.dy;
        fp += vector(sfx, sfy, sfz);
        tp += vector(dy*sfz - dz*sfy, dz*sfx - srfz, srfy - dy*sfx);
    }

    partForce_[part.slot] = fp;
    partTorque_[part.slot] = tp;
}


void Foam::coupling::particleImprint::sumParts
(
    vectorField& force,
    vectorField& torque
) const
{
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


template<class Real>
void Foam::coupling::particleImprint::gather
(
    vectorField& force,
    vectorField& torque
)
{
    // Plane by plane, as imprinted, while the plane's cells are in cache;
    // then each sphere sums its parts in plane order
    const lbm::latticeGrid& g = solver_.grid();
    const Real* F = static_cast<const Real*>(solver_.solidForceData());
    const int nz = planes_.size();
    const std::ptrdiff_t bs = g.blockSize;
    const bool px = periodic_[0];
    #pragma omp parallel for schedule(dynamic)
    for (int kk = 0; kk < nz; ++kk)
    {
        for (const planePart& part : planes_[kk].parts)
        {
            // The kernel has streamed the whole lattice since it wrote
            // these forces: fetch all rows at once rather than miss row
            // after row
            for (label r = part.row0; r < part.row1; ++r)
            {
                const rowSpan& row = planes_[kk].rows[r];
                const int lo = px ? wrapIndex(row.i0, g.nx) : row.i0;
                const int hi = px ? wrapIndex(row.i1, g.nx) : row.i1;
                for (const int i : {lo, hi})
                {
                    const std::ptrdiff_t idx = row.base + i;
                    __builtin_prefetch(F + idx);
                    __builtin_prefetch(F + bs + idx);
                    __builtin_prefetch(F + 2*bs + idx);
                    __builtin_prefetch(gammaSum_.data() + idx);
                }
            }
            partForces<false, Real>
            (
                part, planes_[kk], F, bs, gammaSum_.data(),
                [](const rowSpan& row) { return row.base; }
            );
        }
    }
    sumParts(force, torque);
}


template<class Real>
void* Foam::coupling::particleImprint::beginPlaneT
(
    const int z,
    const char*& solidRows
)
{
    const double t0 = omp_get_wtime();
    const int t = omp_get_thread_num();
    const lbm::latticeGrid& g = solver_.grid();
    const std::ptrdiff_t nxy = std::ptrdiff_t(g.nx)*g.ny;
    planeData& plane = planes_[z];
    double* sums = planeSums_[t].data();
    Real* buf = reinterpret_cast<Real*>(planeFields_[t].data());
    char* rows = planeRows_[t].data();

    imprintParts(plane, sums);
    plane.nCovered = 0;
    plane.volume = 0;
    const int nx = g.nx;
    writePlane<true, Real>
    (
        plane, sums, buf, nxy, planeGamma_[t].data(),
        [nx](const int jj) { return std::ptrdiff_t(jj)*nx; },
        rows, false, plane.nCovered, plane.volume
    );
    solidRows = rows;
    sweepSeconds_[8*t] += omp_get_wtime() - t0;
    return buf;
}


template<class Real>
void Foam::coupling::particleImprint::endPlaneT(const int z)
{
    const double t0 = omp_get_wtime();
    const int t = omp_get_thread_num();
    const lbm::latticeGrid& g = solver_.grid();
    const std::ptrdiff_t nxy = std::ptrdiff_t(g.nx)*g.ny;
    const Real* F = reinterpret_cast<const Real*>(planeFields_[t].data()) + 4*nxy;
    const int nx = g.nx;
    for (const planePart& part : planes_[z].parts)
    {
        partForces<true, Real>
        (
            part, planes_[z], F, nxy, planeGamma_[t].data(),
            [nx](const rowSpan& row) { return std::ptrdiff_t(row.jj)*nx; }
        );
    }
    sweepSeconds_[8*t + 1] += omp_get_wtime() - t0;
}


void Foam::coupling::particleImprint::makeFieldsCurrent()
{
    if (single_)
    {
        imprintAll<float>();
    }
    else
    {
        imprintAll<double>();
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
    planeSums_(),
    byPlanes_(false),
    fieldsCurrent_(true),
    x_(),
    v_(),
    omega_(),
    R_(),
    planeFields_(),
    planeGamma_(),
    planeRows_(),
    sweepSeconds_(),
    single_(solver.precision() == "single"),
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
    const vectorField& omega,
    const bool byPlanes
)
{
    x_ = x;
    R_ = R;
    v_ = v;
    omega_ = omega;
    byPlanes_ = byPlanes;
    if (!byPlanes)
    {
        solver_.setSolidPlanes(nullptr);
        makeFieldsCurrent();
        return;
    }

    assignParts(x, R);

    const lbm::latticeGrid& g = solver_.grid();
    const std::size_t nxy = std::size_t(g.nx)*g.ny;
    const std::size_t realSize = single_ ? 4 : 8;
    const int nT = planeSums_.size();
    planeFields_.resize(nT);
    planeGamma_.resize(nT);
    planeRows_.resize(nT);
    for (int t = 0; t < nT; ++t)
    {
        planeFields_[t].resize((7*nxy*realSize + 7)/8, 0.0);
        planeGamma_[t].resize(nxy, 0.0);
        planeRows_[t].resize(g.ny, 0);
    }
    sweepSeconds_.resize(8*nT, 0.0);

    // Until forces() of this step
    solver_.setSolidPlanes(this);
    byPlanes_ = true;
    fieldsCurrent_ = false;
}


void* Foam::coupling::particleImprint::beginPlane
(
    const int z,
    const char*& solidRows
)
{
    return single_
      ? beginPlaneT<float>(z, solidRows)
      : beginPlaneT<double>(z, solidRows);
}


void Foam::coupling::particleImprint::endPlane(const int z)
{
    single_ ? endPlaneT<float>(z) : endPlaneT<double>(z);
}


void Foam::coupling::particleImprint::sweepSeconds
(
    double& imprinting,
    double& forces
)
{
    const int nT = sweepSeconds_.size()/8;
    imprinting = 0;
    forces = 0;
    for (int t = 0; t < nT; ++t)
    {
        imprinting += sweepSeconds_[8*t];
        forces += sweepSeconds_[8*t + 1];
        sweepSeconds_[8*t] = 0;
        sweepSeconds_[8*t + 1] = 0;
    }
    if (nT)
    {
        imprinting /= nT;
        forces /= nT;
    }
}


void Foam::coupling::particleImprint::forces
(
    vectorField& force,
    vectorField& torque
)
{
    if (byPlanes_)
    {
        // The parts' forces were taken during the sweep
        solver_.setSolidPlanes(nullptr);
        sumParts(force, torque);
        sumPlaneStatistics();
    }
    else if (single_)
    {
        gather<float>(force, torque);
    }
    else
    {
        gather<double>(force, torque);
    }
}


// ************************************************************************* //
