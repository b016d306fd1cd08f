/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "particleImprint.H"
#include <cmath>
#include <algorithm>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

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
    const std::ptrdiff_t bs = g.blockSize;
    const int n[3] = {g.nx, g.ny, g.nz};
    const label nP = x.size();
    Real* s = static_cast<Real*>(solver_.solidData());

    // Clear the cells of the previous imprint
    {
        const std::ptrdiff_t nOld = touched_.size();
        const std::ptrdiff_t* old = touched_.data();
        #pragma omp parallel for schedule(static)
        for (std::ptrdiff_t c = 0; c < nOld; ++c)
        {
            const std::ptrdiff_t idx = old[c];
            gammaSum_[idx] = 0;
            s[idx] = 0;
            s[bs + idx] = 0;
            s[2*bs + idx] = 0;
            s[3*bs + idx] = 0;
        }
    }
    touched_.clear();
    cells_.resize(nP);

    // z-slabs thicker than a particle's reach (2 R + 3 cells): spheres of
    // slabs of the same parity never share a cell, so each parity runs in
    // parallel without atomics, and every cell sums its spheres in the
    // same order whatever the number of threads
    const scalar Rmax = nP ? max(R) : 0;
    const int reach = int(std::ceil(2*Rmax + 3));
    int nSlabs = std::max(1, n[2]/std::max(reach, 1));
    if (periodic_[2] && nSlabs % 2 == 1)
    {
        // The first and last slab touch across the periodic face
        nSlabs = std::max(1, nSlabs - 1);
    }
    if (nSlabs < 2)
    {
        nSlabs = 1;
    }
    const scalar slabT = scalar(n[2])/nSlabs;

    std::vector<std::vector<label>> slabs(nSlabs);
    for (label p = 0; p < nP; ++p)
    {
        scalar z = x[p].z();
        if (periodic_[2])
        {
            z -= n[2]*std::floor(z/n[2]);
        }
        const int k = std::min(nSlabs - 1, std::max(0, int(z/slabT)));
        slabs[k].push_back(p);
    }

    std::vector<std::vector<std::ptrdiff_t>> newCells(nSlabs);
    scalar volume = 0;

    for (int parity = 0; parity < (nSlabs > 1 ? 2 : 1); ++parity)
    {
        #pragma omp parallel for schedule(dynamic) reduction(+:volume)
        for (int k = parity; k < nSlabs; k += (nSlabs > 1 ? 2 : 1))
        {
            for (const label p : slabs[k])
            {
                std::vector<cellEntry>& list = cells_[p];
                list.clear();
                imprintSphere<Real>(x[p], R[p], v[p], omega[p], list, s, newCells[k]);
                for (const cellEntry& e : list)
                {
                    volume += e.gamma;
                }
            }
        }
    }
    solidVolume_ = volume;

    for (const auto& cells : newCells)
    {
        touched_.insert(touched_.end(), cells.begin(), cells.end());
    }

    // Normalise: B from the clipped sum, velocity the gamma-weighted mean
    const std::ptrdiff_t nTouched = touched_.size();
    #pragma omp parallel for schedule(static)
    for (std::ptrdiff_t c = 0; c < nTouched; ++c)
    {
        const std::ptrdiff_t idx = touched_[c];
        const double G = gammaSum_[idx];
        s[idx] = Real(B(std::min(G, 1.0)));
        s[bs + idx] = Real(s[bs + idx]/G);
        s[2*bs + idx] = Real(s[2*bs + idx]/G);
        s[3*bs + idx] = Real(s[3*bs + idx]/G);
    }

    nCovered_ = nTouched;
}


template<class Real>
void Foam::coupling::particleImprint::imprintSphere
(
    const vector& c,
    const scalar r,
    const vector& vp,
    const vector& wp,
    std::vector<cellEntry>& list,
    Real* s,
    std::vector<std::ptrdiff_t>& newCells
)
{
    const lbm::latticeGrid& g = solver_.grid();
    const std::ptrdiff_t bs = g.blockSize;
    const int n[3] = {g.nx, g.ny, g.nz};

    // Cells whose centre is within R + sqrt(3)/2 can be covered
    const scalar reach = r + 0.8660254037844386;
    const scalar reach2 = reach*reach;

    const int k0 = int(std::floor(c.z() - reach));
    const int k1 = int(std::floor(c.z() + reach));
    for (int k = k0; k <= k1; ++k)
    {
        int kk = k;
        if (periodic_[2]) { kk = ((k % n[2]) + n[2]) % n[2]; }
        else if (k < 0 || k >= n[2]) { continue; }

        const scalar dz = k + 0.5 - c.z();
        const scalar rz2 = reach2 - dz*dz;
        if (rz2 <= 0) { continue; }
        const scalar ry = std::sqrt(rz2);

        const int j0 = int(std::floor(c.y() - ry));
        const int j1 = int(std::floor(c.y() + ry));
        for (int j = j0; j <= j1; ++j)
        {
            int jj = j;
            if (periodic_[1]) { jj = ((j % n[1]) + n[1]) % n[1]; }
            else if (j < 0 || j >= n[1]) { continue; }

            const scalar dy = j + 0.5 - c.y();
            const scalar ryz2 = rz2 - dy*dy;
            if (ryz2 <= 0) { continue; }
            const scalar rx = std::sqrt(ryz2);

            // Only the cells of this row within reach
            const int i0 = int(std::floor(c.x() - rx - 0.5)) + 1;
            const int i1 = int(std::floor(c.x() + rx - 0.5));
            for (int i = i0; i <= i1; ++i)
            {
                int ii = i;
                if (periodic_[0]) { ii = ((i % n[0]) + n[0]) % n[0]; }
                else if (i < 0 || i >= n[0]) { continue; }

                // Unwrapped cell centre relative to the sphere: the image
                // of the cell nearest to this sphere
                const vector rc(i + 0.5 - c.x(), dy, dz);
                const scalar gamma = fraction_.fraction(rc, r);
                if (gamma <= 0) { continue; }

                const std::ptrdiff_t idx = g.index(ii, jj, kk);
                list.push_back({idx, gamma, rc});

                if (gammaSum_[idx] == 0)
                {
                    newCells.push_back(idx);
                }
                gammaSum_[idx] += gamma;

                const vector us = vp + (wp ^ rc);
                s[bs + idx] += Real(gamma*us.x());
                s[2*bs + idx] += Real(gamma*us.y());
                s[3*bs + idx] += Real(gamma*us.z());
            }
        }
    }
}


template<class Real>
void Foam::coupling::particleImprint::gather
(
    vectorField& force,
    vectorField& torque
) const
{
    const std::ptrdiff_t bs = solver_.grid().blockSize;
    const Real* F = static_cast<const Real*>(solver_.solidForceData());
    const label n = cells_.size();

    force.setSize(n);
    torque.setSize(n);

    #pragma omp parallel for schedule(dynamic, 4)
    for (label p = 0; p < n; ++p)
    {
        vector fp(Zero), tp(Zero);
        for (const cellEntry& e : cells_[p])
        {
            const scalar share = e.gamma/gammaSum_[e.index];
            const vector fc
            (
                F[e.index], F[bs + e.index], F[2*bs + e.index]
            );
            fp += share*fc;
            tp += share*(e.r ^ fc);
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
    cells_(),
    touched_(),
    gammaSum_(),
    nCovered_(0),
    solidVolume_(0)
{
    solver_.enableSolid();
    gammaSum_.assign(solver_.grid().blockSize, 0.0);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::coupling::particleImprint::B(const scalar gamma) const
{
    if (weighting_ == weighting::fraction)
    {
        return gamma;
    }
    const scalar t = tau_ - 0.5;
    return gamma*t/((1 - gamma) + t);
}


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
) const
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
