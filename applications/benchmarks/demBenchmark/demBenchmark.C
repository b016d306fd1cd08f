/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later (links OpenFOAM)
-------------------------------------------------------------------------------
Application
    demBenchmark

Group
    grpBenchmarks

Description
    Speed of the particle module against LIGGGHTS on the dense dry shear
    box of doc/references/peers.md: spheres D uniform in [0.8, 1] x 1e-4 m,
    rho 1165, Hooke kn 1000 N/m, kt = 2/7 kn, mu 0.5, e = 0.7 (for the
    Dmax pair, as one mass-scaled gamma_n, which both codes use),
    dt = t_c/50 of the stiffest pair, gammadot 3000 1/s, periodic x/y,
    plates in z, the top one sheared; a cubic box at phi = 0.55.

    For each particle count: the same random packing (seed 1, linear shear
    profile) is warmed up for warmup steps, then timed over steps steps,
    repeats times; the median rate is printed as particle-steps per second:
    \verbatim
    particles <N> threads <n> lbmDemFoam <steps/s> LIGGGHTS <steps/s> ratio <r>
    \endverbatim
    lbmDemFoam is timed in this process (the module's step: integration,
    neighbour list, contacts and walls, without the host's per-step
    bookkeeping, which -host measures once with the lbmDemFoam binary).
    LIGGGHTS runs the input that liggghtsInput writes (1 rank, or
    'mpirun -np 2' for 2), from the same packing with the same warm-up; its
    rate is from the "Loop time" of the timed run. The 1-minute load
    average of the machine is printed with each line: another busy process
    slows 2-thread and 2-rank runs a lot.

Usage
    \b demBenchmark [OPTION]

    Options:
      - \par -particles '(2000 20000)'
      - \par -threads '(1 2)'
      - \par -repeats 3
      - \par -steps <n>     timed steps (default 2e7/N, at least 500)
      - \par -warmup <n>    warm-up steps (default 2000)
      - \par -skin <s>      neighbour skin in Dmax (default 0.1), both codes
      - \par -noLiggghts    time lbmDemFoam only
      - \par -host          also time the lbmDemFoam binary (host overhead)
      - \par -split         also time 'mpirun -np 2 lbmDemFoam -parallel'
        with the particles split between the 2 processes (decomposition
        split, blocks (2 1 1)) against LIGGGHTS on 2 ranks, from the same
        packing and warm-up; its rate is that of the last progress interval
        (the timed steps), from rank 0, which waits for the other
      - \par -yield         LIGGGHTS ranks yield when idle; with
        OMP_WAIT_POLICY=passive in the environment, the fair choice on a
        machine that other processes keep busy

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "demSolver.H"
#include "randomPacking.H"
#include "liggghtsInput.H"
#include "particleFile.H"
#include "IStringStream.H"
#include "OStringStream.H"
#include "OFstream.H"
#include "OSspecific.H"
#include "mathematicalConstants.H"
#include <chrono>
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <omp.h>

using namespace Foam;

namespace
{

const scalar Dmax = 1e-4, phi = 0.55, gammaDot = 3000;

// e = 0.7 for a pair of Dmax spheres as one mass-scaled gamma_n (1/s)
scalar gammaN()
{
    const scalar m = 1165*constant::mathematical::pi/6*pow3(Dmax);
    const scalar l = std::log(0.7);
    const scalar zeta = -l/std::sqrt(sqr(constant::mathematical::pi) + l*l);
    return 2*zeta*std::sqrt(1000/(m/2));
}


//- The box of the benchmark (the entries of constant/boxProperties)
std::string boxText(const scalar L)
{
    OStringStream os;
    os.precision(12);
    os  << "L (" << L << " " << L << " " << L << ");"
        << " periodic (x y);"
        << " walls { bottom { face zMin; } top { face zMax; U ("
        << gammaDot*L << " 0 0); } }";
    return os.str();
}


//- The particle input (the entries of constant/particlesProperties)
std::string particleText(const scalar skin)
{
    OStringStream os;
    os.precision(12);
    os  << "rho 1165;"
        << " contactModel { type linear; kn 1000; kt " << 2000.0/7
        << "; gammaN " << gammaN() << "; tangentialDamping 0; mu 0.5; }"
        << " stepsPerContact 50; skin " << skin << ";";
    return os.str();
}


dictionary dictFrom(const std::string& text)
{
    IStringStream is(text);
    is.name() = "demBenchmark";
    return dictionary(is);
}


scalar loadAverage()
{
    std::ifstream is("/proc/loadavg");
    scalar l = -1;
    is >> l;
    return l;
}


scalar median(List<scalar> v)
{
    std::sort(v.begin(), v.end());
    const label n = v.size();
    return n ? (n % 2 ? v[n/2] : 0.5*(v[n/2 - 1] + v[n/2])) : 0;
}


// Rate of the timed LIGGGHTS run: the last "Loop time of T on P procs for
// S steps with N atoms"
scalar liggghtsRate(const fileName& dir, const label ranks, const bool yield)
{
    std::string cmd = "cd '" + dir + "' && ";
    if (ranks > 1)
    {
        cmd += "mpirun --allow-run-as-root --oversubscribe -np "
            + std::to_string(ranks) + " ";
        if (yield)
        {
            cmd += "--mca mpi_yield_when_idle 1 ";
        }
    }
    cmd += "liggghts -in in.lmp > log.liggghts 2>&1";
    if (std::system(cmd.c_str()) != 0)
    {
        Warning
            << "LIGGGHTS failed (" << cmd.c_str() << "), see "
            << dir/"log.liggghts" << endl;
        return -1;
    }
    std::ifstream is(dir/"log.liggghts");
    std::string line;
    scalar rate = -1;
    while (std::getline(is, line))
    {
        double T;
        long P, S, N;
        if
        (
            std::sscanf
            (
                line.c_str(),
                "Loop time of %lf on %ld procs for %ld steps with %ld atoms",
                &T, &P, &S, &N
            ) == 4
         && T > 0
        )
        {
            rate = scalar(S)*N/T;
        }
    }
    return rate;
}


//- The options of the run
struct options
{
    labelList counts;
    labelList threads;
    label repeats;
    label warmup;
    scalar skin;
    bool liggghts;
    bool yield;
    bool host;
    bool split;
    int maxThreads;
    fileName tmp;
};


//- The random packing of the benchmark (seed 1) in the solver's cloud,
//  with the linear shear profile
dem::randomPacking::result shearPacking(dem::demSolver& solver)
{
    dem::randomPacking::settings ps;
    ps.Dmax = Dmax;
    ps.phi = phi;
    ps.seed = 1;
    const auto pr =
        dem::randomPacking(solver.domain(), ps).generate(solver.cloud());
    for (label i = 0; i < solver.cloud().size(); ++i)
    {
        solver.cloud().v[i] = vector(gammaDot*solver.cloud().x[i].z(), 0, 0);
    }
    return pr;
}


//- Time nt threads, opt.repeats times from the warmed-up state (ps0,
//  cs0), against LIGGGHTS in ligDir; print the medians
void timeThreads
(
    dem::demSolver& solver,
    const label nt,
    const label steps,
    const options& opt,
    const std::string& ps0,
    const std::string& cs0,
    const fileName& ligDir
)
{
    const label n = solver.cloud().size();
    List<scalar> ours, peer;
    for (label r = 0; r < opt.repeats; ++r)
    {
        omp_set_num_threads(nt);
        {
            IStringStream pis(ps0, IOstream::BINARY);
            IStringStream cis(cs0, IOstream::BINARY);
            solver.readParticles(pis);
            solver.readContacts(cis);
        }
        const auto t0 = std::chrono::steady_clock::now();
        for (label k = 0; k < steps; ++k)
        {
            solver.step(solver.deltaT());
        }
        const scalar sec = std::chrono::duration<double>
        (
            std::chrono::steady_clock::now() - t0
        ).count();
        ours.append(scalar(steps)*n/sec);

        if (opt.liggghts)
        {
            peer.append(liggghtsRate(ligDir, nt, opt.yield));
        }
    }

    const scalar a = median(ours);
    const scalar b = opt.liggghts ? median(peer) : 0;
    Info<< "particles " << n << " threads " << nt
        << " lbmDemFoam " << a << " LIGGGHTS " << b
        << " ratio " << (b > 0 ? a/b : 0)
        << "    (load " << loadAverage() << "; lbmDemFoam " << ours
        << ", LIGGGHTS " << peer << ")" << endl;
}


//- A case of the benchmark's box and unwarmed packing in c, run for
//  nSteps DEM steps with progress lines every reportInterval; returns the
//  number of particles
label writeCase
(
    const fileName& c,
    const options& opt,
    const dictionary& dict,
    const boxDomain& box,
    const scalar L,
    const label nSteps,
    const label reportInterval,
    const scalar deltaT
)
{
    mkDir(c/"system");
    mkDir(c/"constant");
    {
        OFstream os(c/"constant/particlesProperties");
        os  << "FoamFile { version 2.0; format ascii; class dictionary;"
            << " object particlesProperties; }" << nl
            << particleText(opt.skin).c_str() << nl << "writeVTK no;" << nl;
    }
    {
        OFstream os(c/"constant"/boxDomain::dictName);
        os  << "FoamFile { version 2.0; format ascii; class dictionary;"
            << " object " << boxDomain::dictName << "; }" << nl
            << boxText(L).c_str() << nl;
    }
    {
        OFstream os(c/"system/controlDict");
        os  << "FoamFile { version 2.0; format ascii; class dictionary;"
            << " object controlDict; }" << nl
            << "application lbmDemFoam; startFrom startTime;"
            << " startTime 0; stopAt endTime; endTime "
            << (nSteps - 0.5)*deltaT << ";"
            << " deltaT 1; writeControl timeStep; writeInterval "
            << 10*nSteps << "; reportInterval " << reportInterval
            << "; modules { particles { libs (DEM); } }" << nl;
    }
    dem::demSolver fresh(dict, box);
    shearPacking(fresh);
    dem::particleFile::write(c/"0/particles/initial", fresh.cloud());
    return fresh.cloud().size();
}


//- The whole application on a case of the same unwarmed packing, as it
//  starts from it (the host's per-step bookkeeping)
void timeHost
(
    const options& opt,
    const dictionary& dict,
    const boxDomain& box,
    const scalar L,
    const label n,
    const label steps,
    const scalar deltaT
)
{
    const fileName c(opt.tmp/("case" + Foam::name(n)));
    writeCase
    (
        c, opt, dict, box, L, opt.warmup + steps + 1, opt.warmup, deltaT
    );
    const std::string cmd =
        "OMP_NUM_THREADS=1 lbmDemFoam -case '" + c
      + "' > '" + c + "/log' 2>&1";
    if (std::system(cmd.c_str()) == 0)
    {
        Info<< "host: see the progress lines of " << c/"log"
            << " (elapsed time after the warm-up)" << endl;
    }
}


//- The particle-steps/s of the last progress line of a log, or -1
scalar lastRate(const fileName& log)
{
    std::ifstream is(log);
    std::string line;
    scalar rate = -1;
    while (std::getline(is, line))
    {
        const std::size_t k = line.find("particle-steps/s ");
        if (line.find("particles: ") != std::string::npos && k != std::string::npos)
        {
            rate = std::atof(line.c_str() + k + 17);
        }
    }
    return rate;
}


//- The whole application with the particles split between 2 processes,
//  opt.repeats times, against LIGGGHTS on 2 ranks (ligDir), from the same
//  unwarmed packing: the rate of the timed steps after the warm-up
void timeSplit
(
    const options& opt,
    const dictionary& dict,
    const boxDomain& box,
    const scalar L,
    const label steps,
    const scalar deltaT,
    const fileName& ligDir
)
{
    // (the last progress line covers the timed steps only)
    const fileName c(opt.tmp/"split");
    const label n = writeCase
    (
        c, opt, dict, box, L, opt.warmup + steps, steps, deltaT
    );
    {
        OFstream os(c/"system/decomposeParDict");
        os  << "FoamFile { version 2.0; format ascii; class dictionary;"
            << " object decomposeParDict; }" << nl
            << "numberOfSubdomains 2; method simple; coeffs { n (2 1 1); }"
            << nl;
    }

    List<scalar> ours, peer;
    for (label r = 0; r < opt.repeats; ++r)
    {
        std::system(("rm -rf '" + c + "'/processor*").c_str());
        const std::string cmd =
            "cd '" + c + "' && OMP_NUM_THREADS=1 mpirun --allow-run-as-root"
            " --oversubscribe -np 2 lbmDemFoam -parallel > log 2>&1";
        if (std::system(cmd.c_str()) != 0)
        {
            Warning << "the split run failed, see " << c/"log" << endl;
            return;
        }
        ours.append(lastRate(c/"log"));
        if (opt.liggghts)
        {
            peer.append(liggghtsRate(ligDir, 2, opt.yield));
        }
    }
    const scalar a = median(ours);
    const scalar b = opt.liggghts ? median(peer) : 0;
    Info<< "particles " << n << " ranks 2 lbmDemFoam(split) " << a
        << " LIGGGHTS " << b << " ratio " << (b > 0 ? a/b : 0)
        << "    (load " << loadAverage() << "; lbmDemFoam " << ours
        << ", LIGGGHTS " << peer << ")" << endl;
}


//- The benchmark of about N particles: packing, LIGGGHTS input, warm-up,
//  the timed runs of each thread count (and the host once)
void benchmark(const argList& args, const options& opt, const label N)
{
    // A cube holding about N spheres
    const scalar L = std::cbrt
    (
        N*dem::randomPacking::meanVolume(Dmax, 0.8)/phi
    );
    const dictionary dict(dictFrom(particleText(opt.skin)));
    const boxDomain box(dictFrom(boxText(L)));
    dem::demSolver solver(dict, box);

    const auto pr = shearPacking(solver);
    solver.initialise();
    const label n = solver.cloud().size();
    const label steps = args.getOrDefault<label>
    (
        "steps", max(label(500), label(2e7/n))
    );

    Info<< "particles " << n << " (box " << L/Dmax << " Dmax, phi "
        << pr.phi << ", packing " << pr.seconds << " s), dt "
        << solver.deltaT() << " s, timed " << steps << " steps" << endl;

    // LIGGGHTS input from the unwarmed packing, warm-up in the script
    const fileName ligDir(opt.tmp/("N" + Foam::name(n)));
    if (opt.liggghts)
    {
        dem::liggghtsInput::settings ls;
        ls.nSteps = steps;
        ls.warmupSteps = opt.warmup;
        ls.timing = true;
        ls.thermoInterval = steps;
        dem::liggghtsInput(solver).write(ligDir, ls);
    }

    // The warmed-up state, restored before every timed run (warmed
    // up on one thread: spinning threads crawl on a loaded machine)
    omp_set_num_threads(1);
    for (label k = 0; k < opt.warmup; ++k)
    {
        solver.step(solver.deltaT());
    }
    Info<< "    after the warm-up: " << scalar(solver.neighbours().nPairs())/n
        << " listed pairs and " << scalar(solver.nPairContacts())/n
        << " contacts per particle, " << solver.neighbours().nBuilds()
        << " list builds" << endl;
    OStringStream ps0(IOstream::BINARY), cs0(IOstream::BINARY);
    solver.writeParticles(ps0);
    solver.writeContacts(cs0);

    for (const label nt : opt.threads)
    {
        timeThreads(solver, nt, steps, opt, ps0.str(), cs0.str(), ligDir);
        omp_set_num_threads(opt.maxThreads);
    }

    if (opt.host && N == opt.counts.first())
    {
        timeHost(opt, dict, box, L, n, steps, solver.deltaT());
    }
    if (opt.split)
    {
        timeSplit(opt, dict, box, L, steps, solver.deltaT(), ligDir);
    }
    Info<< endl;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Times the particle module and LIGGGHTS on the dense dry shear box"
    );
    argList::noParallel();
    argList::noBanner();
    argList::addOption("particles", "list", "Particle counts (2000 20000)");
    argList::addOption("threads", "list", "Thread counts (1 2)");
    argList::addOption("repeats", "n", "Repeats per case (3)");
    argList::addOption("steps", "n", "Timed steps (2e7/N, >= 500)");
    argList::addOption("warmup", "n", "Warm-up steps (2000)");
    argList::addOption("skin", "s", "Neighbour skin in Dmax (0.1)");
    argList::addBoolOption("noLiggghts", "Time lbmDemFoam only");
    argList::addBoolOption("host", "Also time the lbmDemFoam binary");
    argList::addBoolOption
    (
        "split",
        "Also time mpirun -np 2 lbmDemFoam -parallel, particles split,"
        " against LIGGGHTS on 2 ranks"
    );
    argList::addBoolOption
    (
        "yield",
        "LIGGGHTS ranks yield when idle (mpi_yield_when_idle; use with"
        " OMP_WAIT_POLICY=passive for lbmDemFoam) on a loaded machine"
    );

    argList args(argc, argv, false, false, false);

    options opt;
    opt.counts =
        args.getOrDefault<labelList>("particles", labelList({2000, 20000}));
    opt.threads = args.getOrDefault<labelList>("threads", labelList({1, 2}));
    opt.repeats = args.getOrDefault<label>("repeats", 3);
    opt.warmup = args.getOrDefault<label>("warmup", 2000);
    opt.skin = args.getOrDefault<scalar>("skin", 0.1);
    opt.liggghts =
        !args.found("noLiggghts") && std::system("command -v liggghts > /dev/null") == 0;
    opt.yield = args.found("yield");
    opt.host = args.found("host");
    opt.split = args.found("split");
    opt.maxThreads = omp_get_max_threads();

    char tmpl[] = "/tmp/demBenchmarkXXXXXX";
    opt.tmp = mkdtemp(tmpl);

    Info<< "demBenchmark: dense dry shear, phi " << phi << ", gammadot "
        << gammaDot << " 1/s, skin " << opt.skin << " Dmax, " << opt.repeats
        << " repeats (median), warm-up " << opt.warmup << " steps; "
        << opt.maxThreads << " hardware threads; OMP_WAIT_POLICY="
        << (getEnv("OMP_WAIT_POLICY").size() ? getEnv("OMP_WAIT_POLICY") : "default")
        << (opt.yield ? ", MPI ranks yield" : "")
        << "; work in " << opt.tmp << nl;
    if (!opt.liggghts)
    {
        Info<< "LIGGGHTS: not run" << nl;
    }
    Info<< endl;

    for (const label N : opt.counts)
    {
        benchmark(args, opt, N);
    }

    Info<< "End" << nl << endl;
    return 0;
}


// ************************************************************************* //
