/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later (links OpenFOAM)
-------------------------------------------------------------------------------
Application
    createParticles

Group
    grpPreProcessingUtilities

Description
    Fills the box of the case (constant/boxProperties: L, periodic, walls)
    with a random packing of polydisperse spheres,
    D uniform in [alpha Dmax, Dmax], at a requested solid fraction phi,
    reproducible from a seed, with the largest overlap below maxOverlap D,
    and writes the initial particle file of the case,
    <startTime>/particles/initial (see randomPacking for the method).

    Prints the solid fraction reached (phi is met to within one particle),
    the largest overlap and the cost. A solid fraction that cannot be
    reached is refused: above the densest packing (0.7405) at once, and
    when the overlap removal stalls (random packings jam near 0.64; walls
    lower that in thin boxes) after maxIterations, with the phi reached.

    With -liggghts <dir> it also writes the case (box, walls, linear contact
    model, particles, time step) as a LIGGGHTS input, dir/data.lmp and
    dir/in.lmp, for a cross-check with the peer code: the run length is
    that of system/controlDict; the optional 'liggghts' sub-dictionary
    sets the output (sampleInterval, writeInterval: means of the plate
    forces and contact counts; track: particle ids written every step).
    With -noPacking the existing initial particle file is converted
    instead of making a new packing.

Usage
    \b createParticles [-phi <phi>] [-seed <n>] [-dict <file>]
        [-liggghts <dir>] [-noPacking]

    system/createParticlesDict:
    \verbatim
    Dmax            1e-4;       // largest diameter (m)
    alpha           0.8;        // D uniform in [alpha Dmax, Dmax]
    phi             0.55;       // solid fraction
    seed            1;
    maxOverlap      1e-3;       // largest overlap/D accepted
    maxIterations   200000;     // overlap-removal iterations
    initialVelocity shear;      // none | shear: linear profile between
                                // the wall velocities
    liggghts                    // optional, for -liggghts
    {
        sampleInterval  10;     // steps between samples
        writeInterval   1000;   // steps between written means
        track           (0 1);  // particle ids, every step
    }
    \endverbatim

    \table
        Property      | Description                     | Required | Default
        Dmax          | largest diameter (m)            | yes |
        alpha         | smallest/largest diameter, (0, 1] | no | 0.8
        phi           | solid fraction, (0, 0.7405)     | yes |
        seed          | random seed                     | no  | 1
        maxOverlap    | largest overlap/D accepted      | no  | 1e-3
        maxIterations | overlap-removal iterations      | no  | 200000
        initialVelocity | none or shear                 | no  | none
    \endtable

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "IOdictionary.H"
#include "inputChecks.H"
#include "boxDomain.H"
#include "randomPacking.H"
#include "particleFile.H"
#include "liggghtsInput.H"
#include "demSolver.H"
#include "OStringStream.H"

using namespace Foam;

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- The packing settings of the dictionary, -phi and -seed overriding
dem::randomPacking::settings readSettings
(
    const argList& args,
    const dictionary& dict
)
{
    dem::randomPacking::settings s;
    s.Dmax = inputChecks::getPositive(dict, "Dmax", "Largest diameter (m)");
    s.alpha = inputChecks::getScalarOrDefault
    (
        dict, "alpha", 0.8, 0, 1, true,
        "Smallest over largest diameter: D uniform in [alpha Dmax, Dmax]"
    );

    const std::string phiHint
    (
        "The solid fraction, below the densest packing of spheres (0.7405);"
        " random packings jam near 0.64"
    );
    if (args.found("phi"))
    {
        s.phi = args.get<scalar>("phi");
        if (!(s.phi > 0 && s.phi < dem::randomPacking::phiClosePacked))
        {
            FatalErrorInFunction
                << "Option -phi " << s.phi << " is out of range: allowed (0, "
                << dem::randomPacking::phiClosePacked << ")" << nl << "    "
                << phiHint.c_str() << exit(FatalError);
        }
    }
    else
    {
        s.phi = inputChecks::getScalar
        (
            dict, "phi", 0, dem::randomPacking::phiClosePacked - SMALL, true,
            phiHint
        );
    }
    s.seed = args.getOrDefault<label>
    (
        "seed", inputChecks::getLabelOrDefault(dict, "seed", 1, 0, labelMax)
    );
    s.maxOverlap = inputChecks::getScalarOrDefault
    (
        dict, "maxOverlap", 1e-3, 0, 0.5, true,
        "Largest overlap/D accepted"
    );
    s.maxIterations = inputChecks::getLabelOrDefault
    (
        dict, "maxIterations", 200000, 1, labelMax
    );
    return s;
}


//- Refuse a box with walls less than Dmax apart
void checkBox
(
    const boxDomain& domain,
    const dem::randomPacking::settings& s,
    const IOdictionary& particlesDict
)
{
    for (direction d = 0; d < 3; ++d)
    {
        if (!domain.periodic(d) && domain.L()[d] < s.Dmax)
        {
            FatalIOErrorInFunction(particlesDict)
                << "The box is " << domain.L()[d] << " m between the walls"
                << " in direction " << boxDomain::directionNames[d]
                << ", less than Dmax = " << s.Dmax << " m" << exit(FatalIOError);
        }
    }
}


//- The packing into cloud; refused (with the phi reached) if the overlap
//  removal did not converge
dem::randomPacking::result makePacking
(
    const argList& args,
    const dictionary& dict,
    const IOdictionary& particlesDict,
    const boxDomain& domain,
    const dem::randomPacking::settings& s,
    dem::particleCloud& cloud
)
{
    Info<< "Random packing in the box of " << particlesDict.objectPath() << nl
        << "    D uniform in [" << s.alpha*s.Dmax << ", " << s.Dmax << "] m,"
        << " phi = " << s.phi << ", seed " << s.seed
        << ", max overlap " << s.maxOverlap << " D" << nl;

    const dem::randomPacking packing(domain, s);
    const dem::randomPacking::result res = packing.generate(cloud);

    Info<< "    " << res.nParticles << " particles, phi reached "
        << res.phi << ", largest overlap " << res.maxOverlap << " D, "
        << res.iterations << " iterations, " << res.seconds << " s" << nl;

    if (!res.converged)
    {
        OStringStream os;
        os  << "phi = " << s.phi << " is not reachable in this box: after "
            << res.iterations << " overlap-removal iterations the largest"
            << " overlap is still " << res.maxOverlap << " D (allowed "
            << s.maxOverlap << " D)." << nl
            << "    Random packings of these spheres jam near phi = 0.64 in"
            << " the bulk, lower near walls: lower phi (or raise"
            << " maxIterations if it was still falling)";
        if (args.found("phi"))
        {
            FatalErrorInFunction
                << "Option -phi: " << os.str().c_str() << exit(FatalError);
        }
        inputChecks::fatal(dict, "phi", os.str());
    }
    return res;
}


//- Initial velocities: none (zero), or shear, a linear profile between
//  the velocities of the two walls
void setInitialVelocity
(
    const word& initialVelocity,
    const dictionary& dict,
    const boxDomain& domain,
    dem::particleCloud& cloud
)
{
    if (initialVelocity != "shear")
    {
        return;
    }

    const auto& walls = domain.walls();
    if (walls.size() != 2)
    {
        inputChecks::fatal
        (
            dict, "initialVelocity",
            "initialVelocity shear needs exactly two walls"
        );
    }
    const label a = walls[0].axis();
    const scalar L = domain.L()[a];
    const label lo = (walls[0].face % 2 ? 1 : 0);
    const vector U0(walls[lo].U), U1(walls[1 - lo].U);
    forAll(cloud.x, i)
    {
        cloud.v[i] = U0 + (U1 - U0)*cloud.x[i][a]/L;
    }
}


//- A new packing written to the initial particle file out
void createPacking
(
    const argList& args,
    const dictionary& dict,
    const IOdictionary& particlesDict,
    const boxDomain& domain,
    const fileName& out
)
{
    const dem::randomPacking::settings s(readSettings(args, dict));

    // (read before the packing: a bad entry is refused at once)
    const word initialVelocity
    (
        inputChecks::getChoice(dict, "initialVelocity", {"none", "shear"}, "none")
    );

    checkBox(domain, s, particlesDict);

    dem::particleCloud cloud;
    const dem::randomPacking::result res =
        makePacking(args, dict, particlesDict, domain, s, cloud);

    setInitialVelocity(initialVelocity, dict, domain, cloud);

    OStringStream note;
    note<< "createParticles: phi " << res.phi << ", seed " << s.seed
        << ", D in [" << s.alpha*s.Dmax << ", " << s.Dmax << "] m";
    dem::particleFile::write(out, cloud, note.str());
    Info<< "    written " << out << nl;
}


//- The case, with the particles of the file out, as a LIGGGHTS input in
//  dir; the run length is that of the controlDict
void writeLiggghts
(
    const fileName& dir,
    const Time& runTime,
    const dictionary& dict,
    const IOdictionary& particlesDict,
    const boxDomain& domain,
    const fileName& out
)
{
    dem::demSolver solver(particlesDict, domain);
    const dictionary fileDict
    (
        dem::particleFile::read(out, solver.cloud())
    );
    solver.checkWalls(fileDict);
    solver.initialise();

    const dictionary& ld = dict.subOrEmptyDict("liggghts");
    dem::liggghtsInput::settings ls;
    ls.nSteps = label
    (
        (runTime.endTime().value() - runTime.value())/solver.deltaT()
      + 0.5
    );
    ls.sampleInterval =
        inputChecks::getLabelOrDefault(ld, "sampleInterval", 10, 1, labelMax);
    ls.writeInterval =
        inputChecks::getLabelOrDefault(ld, "writeInterval", 1000, 1, labelMax);
    ls.track = inputChecks::getListOrDefault<labelList>(ld, "track", labelList());
    ls.thermoInterval = max(ls.nSteps/10, label(1));

    dem::liggghtsInput(solver).write(dir, ls);
    Info<< "    LIGGGHTS input " << dir/"in.lmp" << " and "
        << dir/"data.lmp" << ": " << ls.nSteps << " steps of "
        << solver.deltaT() << " s" << nl;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Random packing of polydisperse spheres at a solid fraction:"
        " writes <startTime>/particles/initial"
    );
    argList::noParallel();
    argList::addOption("phi", "value", "Solid fraction (overrides the dict)");
    argList::addOption("seed", "n", "Random seed (overrides the dict)");
    argList::addOption
    (
        "dict", "file", "Alternative to system/createParticlesDict"
    );
    argList::addOption
    (
        "module", "name", "Particle module name (default particles)"
    );
    argList::addOption
    (
        "liggghts", "dir", "Also write the case as a LIGGGHTS input in dir"
    );
    argList::addBoolOption
    (
        "noPacking",
        "No new packing: use the existing initial particle file (-liggghts)"
    );

    #include "setRootCase.H"
    #include "createTime.H"

    const word moduleName(args.getOrDefault<word>("module", "particles"));

    IOdictionary particlesDict
    (
        IOobject
        (
            moduleName + "Properties",
            runTime.constant(),
            runTime,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    );

    const fileName dictPath
    (
        args.getOrDefault<fileName>
        (
            "dict", runTime.system()/"createParticlesDict"
        )
    );
    IOdictionary dict
    (
        IOobject
        (
            dictPath.name(),
            dictPath.isAbsolute() ? dictPath.path() : fileName(dictPath.path()),
            runTime,
            args.found("noPacking") ? IOobject::READ_IF_PRESENT : IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    );

    const boxDomain domain(boxDomain::read(runTime, &particlesDict));
    const fileName out(runTime.timePath()/moduleName/"initial");

    if (!args.found("noPacking"))
    {
        createPacking(args, dict, particlesDict, domain, out);
    }

    if (args.found("liggghts"))
    {
        writeLiggghts
        (
            args.get<fileName>("liggghts"), runTime, dict, particlesDict,
            domain, out
        );
    }

    Info<< nl << "End" << nl << endl;

    return 0;
}


// ************************************************************************* //
