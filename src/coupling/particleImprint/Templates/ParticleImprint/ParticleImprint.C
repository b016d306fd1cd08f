/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "ParticleImprint.H"
#include "error.H"
#include <omp.h>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class Real>
Foam::lbm::solidExchange<Real>&
Foam::coupling::ParticleImprint<Real>::exchange(lbm::lbmSolver& solver)
{
    lbm::solidExchange<Real>* e = solver.solidExchangeOf<Real>();
    if (!e)
    {
        FatalErrorInFunction
            << "An imprint of " << sizeof(Real)*8 << "-bit fields on a "
            << solver.precision() << " precision solver"
            << abort(FatalError);
    }
    return *e;
}


template<class Real>
void Foam::coupling::ParticleImprint<Real>::imprintAll()
{
    const lbm::latticeGrid& g = cover_.grid();
    const int nz = g.nz;
    Real* s = solver_.solidFieldData();
    char* solidRows = solver_.solidRows();

    // Each plane by one thread: imprinted sphere by sphere in their order,
    // then written
    #pragma omp parallel for schedule(dynamic)
    for (int kk = 0; kk < nz; ++kk)
    {
        sphereCover::planeData& plane = cover_.plane(kk);
        double* sums = fields_.sums(omp_get_thread_num());
        fields_.coverPlane(cover_, kk, sums);
        plane.nCovered = 0;
        plane.volume = 0;
        fields_.writePlane<false, Real>
        (
            plane, sums, s, g.blockSize, gammaSum_.data(),
            [&](const int jj) { return g.index(0, jj, kk); },
            solidRows + std::ptrdiff_t(g.ny)*kk, true,
            plane.nCovered, plane.volume
        );
    }
    sumPlaneStatistics();
}


template<class Real>
void Foam::coupling::ParticleImprint<Real>::gather
(
    vectorField& force,
    vectorField& torque,
    const bool accumulate
)
{
    // Plane by plane, as imprinted, while the plane's cells are in cache;
    // then each sphere sums its parts in plane order
    const lbm::latticeGrid& g = cover_.grid();
    const Real* F = solver_.solidForceData();
    const Real* B = solver_.solidFieldData();
    const double* GS = gammaSum_.data();
    const int nz = cover_.nPlanes();
    const std::ptrdiff_t bs = g.blockSize;
    const bool px = cover_.periodic(0);

    #pragma omp parallel for schedule(dynamic)
    for (int kk = 0; kk < nz; ++kk)
    {
        const sphereCover::planeData& plane = cover_.plane(kk);
        for (const sphereCover::planePart& part : plane.parts)
        {
            // The kernel has streamed the whole lattice since it wrote
            // these forces: fetch all rows at once rather than miss row
            // after row
            for (label r = part.row0; r < part.row1; ++r)
            {
                const sphereCover::rowSpan& row = plane.rows[r];
                const int lo = px ? wrapIndex(row.i0, g.nx) : row.i0;
                const int hi = px ? wrapIndex(row.i1, g.nx) : row.i1;
                for (const int i : {lo, hi})
                {
                    const std::ptrdiff_t idx = row.base + i;
                    __builtin_prefetch(F + idx);
                    __builtin_prefetch(F + bs + idx);
                    __builtin_prefetch(F + 2*bs + idx);
                    __builtin_prefetch(GS + idx);
                }
            }
            fields_.partForces<false, Real>
            (
                part, plane, F, bs, GS, B,
                [](const sphereCover::rowSpan& row) { return row.base; }
            );
        }
    }
    fields_.sumParts(cover_.partStart(), force, torque, accumulate);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class Real>
Foam::coupling::ParticleImprint<Real>::ParticleImprint
(
    lbm::lbmSolver& solver,
    const solidFractionModel& fraction,
    const weighting w,
    const scalar tau
)
:
    particleImprint(solver, fraction, w, tau),
    solver_(exchange(solver)),
    planes_(cover_, fields_),
    gammaSum_()
{
    solver.enableSolid();
    gammaSum_.assign(solver.grid().blockSize, 0.0);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Real>
void Foam::coupling::ParticleImprint<Real>::imprintCover(const bool byPlanes)
{
    byPlanes_ = byPlanes;
    fields_.prepare(omp_get_max_threads(), cover_.nParts());

    if (!byPlanes)
    {
        solver_.setSolidPlanes(nullptr);
        imprintAll();
        return;
    }

    // Until forces() of this step
    planes_.prepare(fields_.nThreads());
    solver_.setSolidPlanes(&planes_);
}


template<class Real>
void Foam::coupling::ParticleImprint<Real>::forces
(
    vectorField& force,
    vectorField& torque,
    const bool accumulate
)
{
    if (byPlanes_)
    {
        // The parts' forces were taken during the sweep
        solver_.setSolidPlanes(nullptr);
        fields_.sumParts(cover_.partStart(), force, torque, accumulate);
        sumPlaneStatistics();
    }
    else
    {
        gather(force, torque, accumulate);
    }
    shiftTorques(force, torque);
}


// ************************************************************************* //
