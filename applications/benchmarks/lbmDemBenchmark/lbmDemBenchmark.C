/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Application
    lbmDemBenchmark

Group
    grpBenchmarks

Description
    Cost of the coupled step against the fluid step alone, in one run: for
    each solid fraction a sheared suspension (the plates of the study,
    neutrally buoyant spheres D uniform in [0.8, 1] Dmax, the paper's fluid
    and friction) is set up in a scratch case. A fluid module alone (no
    particles imprinted) and the coupled step (imprint, partially saturated
    cells, forces, the DEM sub-steps of one lattice step, with a second
    fluid module on the same input) are timed in interleaved repeats, so
    that both see the same load of a shared machine. Prints for each
    \verbatim
    phi <phi> cellsPerDiameter <n> coupled/fluid <ratio>
    \endverbatim
    (the median over the repeats of each coupled repeat against the fluid
    repeat before it) and the split of the coupled step, in ms and in
    fluid steps (the mean over the coupled steps against the median
    fluid step), with the sum of the partially saturated fluid step and the
    DEM sub-steps: the least the ratio could be with an imprint and force
    sums that cost nothing; and the range of the repeats' ratios, with the
    number of repeats whose fluid-alone step strayed more than 30 % from
    its median (a host disturbed by other work).

Usage
    \b lbmDemBenchmark [OPTION]

    Options:
      - \par -phi \<list\>         solid fractions (default (0.1 0.3 0.55))
      - \par -cellsPerDiameter \<n\>  cells per Dmax (default 8)
      - \par -box \<n\>            box edge in Dmax (default 8)
      - \par -steps \<n\>          steps per repeat (default 20)
      - \par -repeats \<n\>        repeats (default 3)
      - \par -solidFraction \<name\>  planeCut (default), exact, subSampled or
                                  edgeLength
      - \par -solidFractionInterval \<k\>  lattice steps between two
                                  computations of the spheres' cells
                                  (default 1: every step)
      - \par -subCycles \<n\>      DEM sub-steps per lattice step (default
                                  auto: t_c/50)
      - \par -dir \<dir\>          scratch directory (default /tmp)

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "boxDomain.H"
#include "Time.H"
#include "OFstream.H"
#include "lbmFluid.H"
#include "demParticles.H"
#include "lbmDemCoupling.H"
#include "IOmanip.H"
#include <chrono>
#include <algorithm>
#include <vector>
#include <cstdlib>
#include <sstream>

using namespace Foam;

namespace
{

std::string num(const double v)
{
    std::ostringstream os;
    os.precision(17);
    os << v;
    return os.str();
}


double now()
{
    return std::chrono::duration<double>
    (
        std::chrono::steady_clock::now().time_since_epoch()
    ).count();
}


void writeFile(const fileName& path, const std::string& object, const std::string& body)
{
    mkDir(path.path());
    OFstream os(path);
    os  << "FoamFile { version 2.0; format ascii; class dictionary; object "
        << object.c_str() << "; }" << nl << body.c_str() << nl;
}


// The scratch case of one solid fraction
void makeCase
(
    const fileName& dir,
    const scalar phi,
    const label cells,
    const label box,
    const word& solidFraction,
    const label solidFractionInterval,
    const word& subCycles
)
{
    // The paper's base group: D = 0.071 mm, eta_f = 0.0206 Pa s,
    // rho = 1165 kg/m^3, mu_p = 0.5; plates at +-U, gammadot = 2U/H
    const scalar Dmax = 7.1e-5;
    const scalar dx = Dmax/cells;
    const scalar L = box*Dmax;
    const scalar U = 0.3;                   // lattice Mach ~ 0.03 at tau 0.8
    OStringStream s;

    s   << "application lbmDemFoam; startFrom startTime; startTime 0;"
        << " stopAt endTime; endTime 1; deltaT 1; writeControl timeStep;"
        << " writeInterval 1000000; modules { fluid { libs (LBM); }"
        << " particles { libs (DEM); } coupling { libs (LBMDEM); } }";
    writeFile(dir/"system/controlDict", "controlDict", s.str());

    writeFile
    (
        dir/"constant"/boxDomain::dictName, boxDomain::dictName,
        "L (" + num(L) + " " + num(L) + " "
      + num(L) + "); periodic (x y);"
        " walls { bottom { face zMin; U (" + num(-U) + " 0 0); }"
        " top { face zMax; U (" + num(U) + " 0 0); } }"
    );
    writeFile
    (
        dir/"constant/fluidProperties", "fluidProperties",
        "lattice D3Q15; collision TRT; precision double; dx "
      + num(dx) + "; rho 1165; mu 0.0206; tau 0.8;"
        " initialFlow couette; writeVTK no;"
    );
    writeFile
    (
        dir/"constant/particlesProperties", "particlesProperties",
        "rho 1165; contactModel { type linear; kn 1000;"
        " restitution 0.7; mu 0.5; } writeVTK no;"
    );
    writeFile
    (
        dir/"constant/couplingProperties", "couplingProperties",
        "solidFraction " + solidFraction + "; solidFractionInterval "
      + std::to_string(solidFractionInterval) + "; subCycles " + subCycles
      + ";"
    );
    writeFile
    (
        dir/"system/createParticlesDict", "createParticlesDict",
        "Dmax " + num(Dmax) + "; alpha 0.8; phi "
      + num(phi) + "; seed 1; initialVelocity shear;"
    );

    const std::string cmd =
        "createParticles -case '" + dir + "' > '" + dir + "/log.createParticles' 2>&1";
    if (std::system(cmd.c_str()) != 0)
    {
        FatalErrorInFunction
            << "createParticles failed for phi " << phi << "; see "
            << dir/"log.createParticles" << exit(FatalError);
    }
}


double median(std::vector<double> v)
{
    std::sort(v.begin(), v.end());
    return v[v.size()/2];
}

} // End anonymous namespace


int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Cost of the coupled LBM-DEM step against the fluid step alone"
    );
    argList::noBanner();
    argList::noParallel();
    argList::removeOption("case");
    argList::addOption("phi", "list", "Solid fractions (default (0.1 0.3 0.55))");
    argList::addOption("cellsPerDiameter", "n", "Cells per Dmax (default 8)");
    argList::addOption("box", "n", "Box edge in Dmax (default 8)");
    argList::addOption("steps", "n", "Steps per repeat (default 20)");
    argList::addOption("repeats", "n", "Repeats (default 3)");
    argList::addOption("solidFraction", "name", "Solid fraction method");
    argList::addOption
    (
        "solidFractionInterval", "k",
        "Lattice steps between two computations of the spheres' cells"
        " (default 1)"
    );
    argList::addOption
    (
        "subCycles", "n", "DEM sub-steps per lattice step (default auto)"
    );
    argList::addOption("dir", "dir", "Scratch directory (default /tmp)");
    argList args(argc, argv, false, false, false);

    const scalarList phis
    (
        args.getOrDefault<scalarList>("phi", scalarList({0.1, 0.3, 0.55}))
    );
    const label cells = args.getOrDefault<label>("cellsPerDiameter", 8);
    const label box = args.getOrDefault<label>("box", 8);
    const label nSteps = args.getOrDefault<label>("steps", 20);
    const label repeats = args.getOrDefault<label>("repeats", 3);
    const word fraction = args.getOrDefault<word>("solidFraction", "planeCut");
    const label interval = args.getOrDefault<label>("solidFractionInterval", 1);
    const word subCycles = args.getOrDefault<word>("subCycles", "auto");
    const fileName scratch = args.getOrDefault<fileName>("dir", "/tmp");

    Info<< "# lbmDemBenchmark: box " << box << " Dmax, " << cells
        << " cells per Dmax (" << box*cells << "^3 lattice), solid fraction "
        << fraction << " computed every " << interval << " lattice step(s), "
        << nSteps << " steps x " << repeats << " repeats (median)" << nl;

    for (const scalar phi : phis)
    {
        const fileName dir
        (
            scratch/("lbmDemBenchmark_phi" + Foam::name(phi))
        );
        if (isDir(dir))
        {
            rmDir(dir);
        }
        makeCase(dir, phi, cells, box, fraction, interval, subCycles);

        Time runTime(Time::controlDictName, fileName(dir.path()), fileName(dir.name()));
        const dictionary& modules = runTime.controlDict().subDict("modules");

        // Two fluid modules on the same input: one alone (no particles
        // ever imprinted), one coupled to the particles
        dictionary aloneDict(modules.subDict("fluid"));
        aloneDict.add("type", "fluid", true);
        aloneDict.add("dictionary", "fluidProperties", true);
        autoPtr<solverModule> fluidAlone =
            solverModule::New("fluidAlone", runTime, aloneDict);
        autoPtr<solverModule> fluid =
            solverModule::New("fluid", runTime, modules.subDict("fluid"));
        autoPtr<solverModule> particles =
            solverModule::New("particles", runTime, modules.subDict("particles"));
        particles->setDeltaT(fluid->deltaT());
        autoPtr<solverModule> coupling =
            solverModule::New("coupling", runTime, modules.subDict("coupling"));
        coupling->setDeltaT(fluid->deltaT());     // its subCycles

        for (label s = 0; s < 2; ++s)
        {
            fluidAlone->evolve();
            coupling->evolve();
        }

        // Interleaved repeats; the ratio is the median of each pair's
        auto timeSteps = [nSteps](solverModule& m)
        {
            const double t0 = now();
            for (label s = 0; s < nSteps; ++s)
            {
                m.evolve();
            }
            return (now() - t0)/nSteps;
        };
        std::vector<double> tFluid, tCoupled, ratio;
        for (label r = 0; r < repeats; ++r)
        {
            tFluid.push_back(timeSteps(fluidAlone()));
            tCoupled.push_back(timeSteps(coupling()));
            ratio.push_back(tCoupled.back()/tFluid.back());
        }

        const demParticles& p = refCast<const demParticles>(particles());
        const FixedList<scalar, 4> split =
            refCast<const lbmDemCoupling>(coupling()).stepSeconds();
        const double tAlone = median(tFluid);
        Info<< "# phi " << phi << ": " << p.cloud().size() << " particles, "
            << p.nSubCycles() << " DEM sub-steps per lattice step; fluid "
            << 1e3*tAlone << " ms/step, coupled "
            << 1e3*median(tCoupled) << " ms/step; coupled split: ";
        coupling->report(Info);
        Info<< nl;

        // The same split in fluid steps: the partially saturated fluid
        // step and the DEM alone set a floor under the ratio that no
        // imprint or force sum, however fast, can lower
        Info<< "# phi " << phi << " split in fluid steps: imprint "
            << setprecision(3) << split[0]/tAlone << ", fluid "
            << split[1]/tAlone << ", forces " << split[2]/tAlone
            << ", particles " << split[3]/tAlone
            << "; fluid + particles " << (split[1] + split[3])/tAlone
            << setprecision(6) << nl;

        // The spread, and the repeats whose fluid-alone step strayed from
        // its median (another process took the cores): their ratios are
        // off, which the median absorbs while they are few
        label disturbed = 0;
        for (const double t : tFluid)
        {
            disturbed += (t > 1.3*tAlone || t < tAlone/1.3);
        }
        Info<< "# phi " << phi << " coupled/fluid over " << repeats
            << " repeats: " << setprecision(3)
            << *std::min_element(ratio.begin(), ratio.end()) << " to "
            << *std::max_element(ratio.begin(), ratio.end())
            << "; repeats with the fluid-alone step 30 % off its median: "
            << disturbed << (disturbed ? " (a disturbed host)" : "")
            << setprecision(6) << nl;

        Info<< "phi " << phi << " cellsPerDiameter " << cells
            << " coupled/fluid " << setprecision(3)
            << median(ratio) << setprecision(6) << endl;

        rmDir(dir);
    }

    return 0;
}


// ************************************************************************* //
