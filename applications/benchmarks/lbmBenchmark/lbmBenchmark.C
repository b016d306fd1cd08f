/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Application
    lbmBenchmark

Group
    grpBenchmarks

Description
    Throughput of the lattice-Boltzmann kernels against the memory-bandwidth
    roofline, both measured in the same run: the STREAM copy bandwidth B
    (bytes read plus written) and, for each lattice and precision, the
    million lattice updates per second (MLUPS) of the fused stream-collide
    step with its boundary passes, in a periodic box. The roofline is
    B/(2 Q s), the rate if each update moved its Q values in and out once at
    the copy bandwidth. In-place (AA-pattern) kernels can beat it, as they
    avoid the write-allocate traffic that copy pays for.

    For each case it prints
    \verbatim
    lattice D3Q15 precision double MLUPS <x> roofline <B/(2 Q s)> fraction <x/roof>
    \endverbatim
    with the median MLUPS of the repeats.

Usage
    \b lbmBenchmark [OPTION]

    Options:
      - \par -size \<N\>       lattice N^3 (default 200)
      - \par -steps \<n\>      steps per repeat (default 10)
      - \par -repeats \<n\>    repeats (default 5)
      - \par -threads \<n\>    OpenMP threads (default: all cores)
      - \par -collision \<name\>  BGK or TRT (default TRT)

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "lbmSolver.H"
#include "collisionModel.H"
#include "memoryBandwidth.H"
#include "IOmanip.H"
#include <omp.h>
#include <chrono>
#include <algorithm>
#include <vector>

using namespace Foam;

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Measure MLUPS of the LBM kernels against the copy-bandwidth roofline"
    );
    argList::noBanner();
    argList::noParallel();
    argList::removeOption("case");
    argList::addOption("size", "N", "Lattice N^3 (default 200)");
    argList::addOption("steps", "n", "Steps per repeat (default 10)");
    argList::addOption("repeats", "n", "Repeats (default 5)");
    argList::addOption("threads", "n", "OpenMP threads (default: all)");
    argList::addOption("collision", "name", "BGK or TRT (default TRT)");
    argList args(argc, argv, false, false, false);

    const label N = args.getOrDefault<label>("size", 200);
    const label nSteps = args.getOrDefault<label>("steps", 10);
    const label repeats = args.getOrDefault<label>("repeats", 5);
    const word collision = args.getOrDefault<word>("collision", "TRT");
    if (args.found("threads"))
    {
        omp_set_num_threads(args.get<label>("threads"));
    }
    const int threads = omp_get_max_threads();

    // Copy bandwidth: two 512 MiB arrays, far beyond the caches
    const lbm::bandwidth bw = lbm::measureBandwidth(std::size_t(512) << 20, 5);

    Info<< "# lbmBenchmark: " << N << "^3 periodic box, " << collision
        << ", " << nSteps << " steps x " << repeats << " repeats (median)"
        << nl << "# threads " << threads << nl
        << "# copy bandwidth B = " << bw.copy/1e9 << " GB/s (STREAM count)"
        << ", in-place update " << bw.update/1e9 << " GB/s" << nl;

    dictionary collisionDict;
    collisionDict.add("collision", collision);
    const lbm::relaxationRates<scalar> rates =
        lbm::collisionModel::New(collisionDict)->rates(0.8);

    const lbm::latticeDomain domain
    (
        labelVector(N, N, N),
        {true, true, true},
        List<lbm::latticeDomain::wall>()
    );

    for (const word lattice : {"D3Q15", "D3Q19"})
    {
        for (const word precision : {"double", "single"})
        {
            autoPtr<lbm::lbmSolver> solver = lbm::lbmSolver::New
            (
                lattice, precision, domain, List<vector>(), rates, Zero,
                collisionDict
            );
            solver->initialise(1, vector(0.02, 0.01, -0.01));

            // Warm up (first touch, caches, frequency)
            for (label s = 0; s < 2; ++s)
            {
                solver->step();
            }

            std::vector<double> mlups;
            for (label r = 0; r < repeats; ++r)
            {
                const auto t0 = std::chrono::steady_clock::now();
                for (label s = 0; s < nSteps; ++s)
                {
                    solver->step();
                }
                const double t = std::chrono::duration<double>
                (
                    std::chrono::steady_clock::now() - t0
                ).count();
                mlups.push_back(domain.nCells()*nSteps/t/1e6);
            }
            std::sort(mlups.begin(), mlups.end());
            const double median = mlups[mlups.size()/2];
            const double roof = bw.copy/solver->bytesPerCell()/1e6;

            Info<< "lattice " << lattice << " precision " << precision
                << " MLUPS " << setprecision(4) << median
                << " roofline " << roof
                << " fraction " << setprecision(3) << median/roof
                << setprecision(6) << endl;
        }
    }

    return 0;
}


// ************************************************************************* //
