/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "ImprintPlanes.H"
#include <omp.h>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class Real>
Foam::coupling::ImprintPlanes<Real>::ImprintPlanes
(
    sphereCover& cover,
    imprintFields& fields
)
:
    cover_(cover),
    fields_(fields),
    planeFields_(),
    planeGamma_(),
    planeRows_(),
    sweepSeconds_()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Real>
void Foam::coupling::ImprintPlanes<Real>::prepare(const int nThreads)
{
    const lbm::latticeGrid& g = cover_.grid();
    const std::size_t nxy = std::size_t(g.nx)*g.ny;
    planeFields_.resize(nThreads);
    planeGamma_.resize(nThreads);
    planeRows_.resize(nThreads);
    for (int t = 0; t < nThreads; ++t)
    {
        planeFields_[t].resize(7*nxy, Real(0));
        planeGamma_[t].resize(nxy, 0.0);
        planeRows_[t].resize(g.ny, 0);
    }
    sweepSeconds_.resize(8*nThreads, 0.0);
}


template<class Real>
void Foam::coupling::ImprintPlanes<Real>::sweepSeconds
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


template<class Real>
Real* Foam::coupling::ImprintPlanes<Real>::beginPlane
(
    const int z,
    const char*& solidRows
)
{
    const double t0 = omp_get_wtime();
    const int t = omp_get_thread_num();
    const int nx = cover_.grid().nx;
    const std::ptrdiff_t nxy = std::ptrdiff_t(nx)*cover_.grid().ny;
    sphereCover::planeData& plane = cover_.plane(z);
    double* sums = fields_.sums(t);
    Real* buf = planeFields_[t].data();
    char* rows = planeRows_[t].data();

    fields_.coverPlane(cover_, z, sums);
    plane.nCovered = 0;
    plane.volume = 0;
    fields_.writePlane<true, Real>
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
void Foam::coupling::ImprintPlanes<Real>::endPlane(const int z)
{
    const double t0 = omp_get_wtime();
    const int t = omp_get_thread_num();
    const int nx = cover_.grid().nx;
    const std::ptrdiff_t nxy = std::ptrdiff_t(nx)*cover_.grid().ny;
    const Real* B = planeFields_[t].data();
    const Real* F = B + 4*nxy;
    const sphereCover::planeData& plane = cover_.plane(z);
    for (const sphereCover::planePart& part : plane.parts)
    {
        fields_.partForces<true, Real>
        (
            part, plane, F, nxy, planeGamma_[t].data(), B,
            [nx](const sphereCover::rowSpan& row)
            {
                return std::ptrdiff_t(row.jj)*nx;
            }
        );
    }
    sweepSeconds_[8*t + 1] += omp_get_wtime() - t0;
}


// ************************************************************************* //
