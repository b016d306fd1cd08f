/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later (links OpenFOAM)
-------------------------------------------------------------------------------
Application
    demDecomposition

Description
    Test of the particles split between processes (dem::particleExchange):
    a dense dry shear box (periodic x and y, plates in z, the top one
    moving; phi 0.55, D uniform in [0.8, 1] Dmax, Hooke contacts with
    friction mu 0.5 and rolling friction) is stepped once whole on the
    master, as a serial run does, and once split into the blocks given,
    one per process. At the end the split run's particles are gathered by
    id and compared with the whole run's: every particle must be owned by
    exactly one process, and positions, velocities and angular velocities
    must agree to the bounds given (round-off: the forces on a particle are
    summed in another order). The wall forces summed over the processes are
    compared with the serial run's at every step.

    Prints the largest differences, the list builds and the particles that
    changed process, and exits 1 if a check fails.

Usage
    \verbatim
    mpirun -np 2 demDecomposition -parallel -blocks '(2 1 1)' \
        [-particles 1500] [-steps 2000] [-xTol 1e-10] [-vTol 1e-8]
    \endverbatim

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "demSolver.H"
#include "randomPacking.H"
#include "IStringStream.H"
#include "OStringStream.H"
#include "PstreamReduceOps.H"
#include "Map.H"
#include "HashSet.H"
#include <omp.h>

using namespace Foam;

namespace
{

const scalar Dmax = 1e-4, phi = 0.55, gammaDot = 3000;

dictionary dictFrom(const std::string& text)
{
    IStringStream is(text);
    is.name() = "demDecomposition";
    return dictionary(is);
}

} // End anonymous namespace


int main(int argc, char *argv[])
{
    argList::addNote("Particles split between processes against one process");
    argList::noBanner();
    argList::addOption("blocks", "(nx ny nz)", "The blocks (one per process)");
    argList::addOption("particles", "n", "About how many particles (1500)");
    argList::addOption("steps", "n", "DEM steps (2000)");
    argList::addOption("xTol", "e", "Bound on |dx|/Dmax (1e-10)");
    argList::addOption("vTol", "e", "Bound on |dv|/(gammadot L) (1e-8)");
    argList args(argc, argv, false, false, false);

    const labelVector blocks(args.get<labelVector>("blocks"));
    const label N = args.getOrDefault<label>("particles", 1500);
    const label steps = args.getOrDefault<label>("steps", 2000);
    const scalar xTol = args.getOrDefault<scalar>("xTol", 1e-10);
    const scalar vTol = args.getOrDefault<scalar>("vTol", 1e-8);

    const scalar L = std::cbrt(N*dem::randomPacking::meanVolume(Dmax, 0.8)/phi);
    OStringStream boxText, particleText;
    boxText.precision(12);
    boxText
        << "L (" << L << " " << L << " " << L << "); periodic (x y);"
        << " walls { bottom { face zMin; } top { face zMax; U ("
        << gammaDot*L << " 0 0); } }";
    particleText
        << "rho 1165; contactModel { type linear; kn 1000; restitution 0.7;"
        << " mu 0.5; rollingFriction 0.05; } stepsPerContact 50; skin 0.1;";
    const dictionary dict(dictFrom(particleText.str()));
    const boxDomain box(dictFrom(boxText.str()));

    // The same packing on every process (made once), with the shear
    // profile
    dem::particleCloud packed;
    {
        dem::demSolver maker(dict, box);
        dem::randomPacking::settings ps;
        ps.Dmax = Dmax;
        ps.phi = phi;
        ps.seed = 1;
        dem::randomPacking(maker.domain(), ps).generate(maker.cloud());
        packed = maker.cloud();
        forAll(packed.x, i)
        {
            packed.v[i] = vector(gammaDot*packed.x[i].z(), 0, 0);
        }
    }
    auto fill = [&](dem::demSolver& solver) { solver.cloud() = packed; };

    const boxDecomposition decomposition(blocks, Pstream::myProcNo());
    if (decomposition.nBlocks() != Pstream::nProcs())
    {
        FatalErrorInFunction
            << "blocks " << blocks << " for " << Pstream::nProcs()
            << " processes" << exit(FatalError);
    }

    // The whole run, on every process (the same, deterministic)
    dem::demSolver whole(dict, box);
    fill(whole);
    whole.initialise();

    // The whole run again on two threads: the forces on a particle summed
    // in another order too, the scale of the round-off's growth
    dem::demSolver whole2(dict, box);
    fill(whole2);
    whole2.initialise();

    dem::demSolver split(dict, box);
    fill(split);
    split.decompose(decomposition);
    split.initialise();
    split.print(Info);

    // This process's particles at the start, to count those that came in
    labelHashSet ownAtStart(SubList<label>(split.cloud().id, split.nOwned()));

    const label nWalls = box.walls().size();
    scalar wallDiff = 0, wallMax = 0;
    for (label k = 0; k < steps; ++k)
    {
        split.step(split.deltaT());
        List<vector> fSplit(split.wallForce());
        Pstream::listCombineGather(fSplit, plusEqOp<vector>());
        if (!Pstream::master())
        {
            continue;       // (the whole runs are the master's)
        }
        whole.step(whole.deltaT());
        omp_set_num_threads(2);
        whole2.step(whole2.deltaT());
        omp_set_num_threads(1);
        for (label wi = 0; wi < nWalls; ++wi)
        {
            const vector& f = fSplit[wi];
            wallDiff = max(wallDiff, mag(f - whole.wallForce()[wi]));
            wallMax = max(wallMax, mag(whole.wallForce()[wi]));
        }
    }

    // The split run's particles gathered by id on the master
    List<labelList> ids(Pstream::nProcs());
    List<vectorField> xs(Pstream::nProcs()), vs(Pstream::nProcs()),
        ws(Pstream::nProcs());
    const label me = Pstream::myProcNo();
    const dem::particleCloud& sc = split.cloud();
    const label n = split.nOwned();
    ids[me] = SubList<label>(sc.id, n);
    xs[me] = SubList<vector>(sc.x, n);
    vs[me] = SubList<vector>(sc.v, n);
    ws[me] = SubList<vector>(sc.omega, n);
    Pstream::gatherList(ids);
    Pstream::gatherList(xs);
    Pstream::gatherList(vs);
    Pstream::gatherList(ws);

    label arrived = 0;
    for (label i = 0; i < split.nOwned(); ++i)
    {
        arrived += !ownAtStart.found(split.cloud().id[i]);
    }
    reduce(arrived, sumOp<label>());

    label builds = split.neighbours().nBuilds();
    reduce(builds, maxOp<label>());

    bool ok = true;
    if (Pstream::master())
    {
        const dem::particleCloud& wc = whole.cloud();
        Map<label> indexOf(2*wc.size());
        forAll(wc.id, i)
        {
            indexOf.insert(wc.id[i], i);
        }
        labelList seen(wc.size(), 0);
        scalar dx = 0, dv = 0, dw = 0, wMax = 0, dx2 = 0;
        const dem::particleCloud& wc2 = whole2.cloud();
        forAll(wc2.id, k)
        {
            const label i = indexOf[wc2.id[k]];
            dx2 = max(dx2, mag(box.minimumImage(wc2.x[k] - wc.x[i])));
        }
        label nSplit = 0;
        forAll(ids, p)
        {
            forAll(ids[p], k)
            {
                const label i = indexOf[ids[p][k]];
                ++seen[i];
                ++nSplit;
                dx = max(dx, mag(box.minimumImage(xs[p][k] - wc.x[i])));
                dv = max(dv, mag(vs[p][k] - wc.v[i]));
                dw = max(dw, mag(ws[p][k] - wc.omega[i]));
                wMax = max(wMax, mag(wc.omega[i]));
            }
            Info<< "process " << p << ": " << ids[p].size() << " particles"
                << nl;
        }
        label nTwice = 0, nNone = 0;
        for (const label s : seen)
        {
            nTwice += s > 1;
            nNone += s == 0;
        }
        const scalar U = gammaDot*L;
        Info<< wc.size() << " particles, " << steps << " steps, "
            << builds << " list builds (" << whole.neighbours().nBuilds()
            << " whole)" << nl
            << arrived << " particles own by another process than at the"
            << " start" << nl
            << "owned twice " << nTwice << ", by none " << nNone << nl
            << "max |dx|/Dmax " << dx/Dmax << nl
            << "max |dx|/Dmax of the whole run on 2 threads against 1 "
            << dx2/Dmax << nl
            << "max |dv|/U " << dv/U << nl
            << "max |domega|/max|omega| " << dw/max(wMax, VSMALL) << nl
            << "max |dF_wall|/max|F_wall| " << wallDiff/max(wallMax, VSMALL)
            << nl;
        ok = arrived > 0 && nTwice == 0 && nNone == 0 && nSplit == wc.size()
          && dx/Dmax < xTol && dv/U < vTol && dw/max(wMax, VSMALL) < vTol
          && wallDiff/max(wallMax, VSMALL) < vTol;
        Info<< (ok ? "PASSED" : "FAILED") << endl;
    }
    reduce(ok, andOp<bool>());
    return ok ? 0 : 1;
}

// ************************************************************************* //
