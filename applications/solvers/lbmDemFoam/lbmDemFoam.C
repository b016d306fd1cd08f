/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later (links OpenFOAM)
-------------------------------------------------------------------------------
Application
    lbmDemFoam

Group
    grpSolvers

Description
    Host of the lattice-Boltzmann fluid, DEM particle and coupling modules.
    The case selects its modules and their libraries in the 'modules'
    dictionary of system/controlDict; this application links no physics
    library. Function objects of the 'functions' dictionary find the module
    data in the Time object registry.

Usage
    \b lbmDemFoam [OPTION]

    Options:
      - \par -postProcess
        Re-run the function objects on written times (with -time,
        -latestTime, ...) from the saved module state; no mesh is needed.
      - \par -parallel
        Run in parallel (mpirun -np N lbmDemFoam -parallel): the box is
        split as system/decomposeParDict says, with no decomposePar step;
        each process writes its state to processor<N>/<time>/.

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "timeSelector.H"
#include "functionObject.H"
#include "solverModuleList.H"
#include "inputChecks.H"
#include "IFstream.H"

using namespace Foam;

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Runs the lattice-Boltzmann / DEM modules that the case selects"
    );
    // There is no decomposePar step: processor directories are written by
    // the run, and the decomposition is checked by the modules
    argList::noCheckProcessorDirectories();
    argList::addBoolOption
    (
        argList::postProcessOptionName,
        "Execute function objects on written times only"
    );
    timeSelector::addOptions();

    functionObject::postProcess = argList::postProcess(argc, argv);

    #include "setRootCase.H"

    // OpenFOAM's Time divides by writeInterval (writeControl runTime): a
    // zero there is a floating-point exception, so refuse it first
    {
        const fileName controlDictPath
        (
            args.rootPath()/args.globalCaseName()/"system"/"controlDict"
        );
        IFstream is(controlDictPath);
        if (is.good())
        {
            const dictionary controlDict(is);
            if (controlDict.found("writeInterval"))
            {
                inputChecks::getPositive(controlDict, "writeInterval");
            }
        }
    }

    #include "createTime.H"

    solverModuleList modules(runTime);

    if (functionObject::postProcess)
    {
        modules.postProcess(args);
        Info<< "End" << nl << endl;
        return 0;
    }

    Info<< "Starting time loop" << nl << endl;

    while (runTime.run())
    {
        ++runTime;
        modules.evolve();
        modules.write();
        modules.report();
    }

    modules.end();
    runTime.printExecutionTime(Info);
    Info<< "End" << nl << endl;

    return 0;
}


// ************************************************************************* //
