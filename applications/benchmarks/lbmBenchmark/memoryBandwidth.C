/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "memoryBandwidth.H"
#include "alignedArray.H"
#include <chrono>
#include <algorithm>

namespace
{

double now()
{
    return std::chrono::duration<double>
    (
        std::chrono::steady_clock::now().time_since_epoch()
    ).count();
}

// A plain loop, kept from becoming memcpy (whose non-temporal stores
// would not be what STREAM's copy measures)
__attribute__((optimize("no-tree-loop-distribute-patterns")))
void copyKernel(const double* __restrict__ a, double* __restrict__ b, long n)
{
    #pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i)
    {
        b[i] = a[i];
    }
}

void updateKernel(double* __restrict__ a, long n)
{
    #pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i)
    {
        a[i] = 0.999*a[i] + 1e-3;
    }
}

} // End anonymous namespace


Foam::lbm::bandwidth Foam::lbm::measureBandwidth
(
    const std::size_t nBytes,
    const int repeats
)
{
    const long n = long(nBytes/sizeof(double));
    alignedArray<double> a(n), b(n);

    #pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i)
    {
        a[i] = double(i);
    }

    double tCopy = 1e30, tUpdate = 1e30;
    for (int r = 0; r < repeats; ++r)
    {
        double t = now();
        copyKernel(a.data(), b.data(), n);
        tCopy = std::min(tCopy, now() - t);

        t = now();
        updateKernel(a.data(), n);
        tUpdate = std::min(tUpdate, now() - t);
    }

    return {16.0*n/tCopy, 16.0*n/tUpdate};
}


// ************************************************************************* //
