/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::solverModuleList

Description
    The modules of a case, read from the \c modules dictionary of
    system/controlDict: loads their libraries (a library that cannot be
    loaded is a fatal error naming the file, the entry and what is
    available, not OpenFOAM's warning for \c libs), constructs the modules in
    the order listed, agrees the time step between them, advances them and
    re-runs function objects on written times (-postProcess) without a mesh.

    The time step: modules with a fixed step (the lattice) must agree; the
    others give an upper bound and sub-cycle. The host sets Time's deltaT
    to the result; the deltaT entry of controlDict is not used.

    Every time directory written is marked complete (uniform/complete)
    once all modules have written into it: a restart from the latest time
    skips, with a message, a directory that a kill cut short.

    The watchdog: every snapshotInterval steps (the smallest any module asks
    for), once every module has passed its checkState(), all take their
    snapshots together. A module that finds its state broken calls
    solverModule::stopAtLastGoodState: all modules go back to that
    snapshot, which is written as a time directory (fluid, particles,
    contact history and coupling of the same step), never over the start
    time's inputs: if the last good state is the start's, nothing is
    written and the case reruns as it is after the fix.

Usage
    \verbatim
    modules
    {
        fluid
        {
            type    fluid;
            libs    (LBM);
        }
    }

    reportInterval  100;    // steps between progress lines (optional)
    \endverbatim

SourceFiles
    solverModuleList.C

\*---------------------------------------------------------------------------*/

#ifndef solverModuleList_H
#define solverModuleList_H

#include "solverModule.H"
#include "PtrList.H"
#include "clockTime.H"

namespace Foam
{

class argList;

/*---------------------------------------------------------------------------*\
                      Class solverModuleList Declaration
\*---------------------------------------------------------------------------*/

class solverModuleList
{
    // Private Data

        Time& runTime_;

        //- The modules, in the order of controlDict
        PtrList<solverModule> modules_;

        //- Steps between progress lines
        label reportInterval_;

        //- Wall clock since the first step
        clockTime clock_;

        //- Time index at the start of this run
        label startIndex_;

        //- Function objects have been checked (after the first step)
        bool checkedFunctionObjects_;

        //- Time of index 0: t = origin + index deltaT, without the drift
        //  of summing deltaT (a restarted run names its times as the
        //  unsplit run does)
        scalar timeOrigin_;

        //- Steps between the modules' snapshots (0: none), and the time
        //  value and index of the last one
        label snapshotInterval_;
        scalar snapshotTime_;
        label snapshotIndex_;

        //- The list of the run, for the watchdog's stop
        static solverModuleList* active_;


    // Private Member Functions

        //- Load the libraries of one module entry, fatal on failure
        void loadLibraries(const word& name, const dictionary& moduleDict);

        //- Agree the step between modules and set it in Time
        void setDeltaT();

        //- Print one progress line
        void printProgress() const;

        //- Check every module and take their snapshots together
        void snapshot();

        //- Mark the current time directory complete
        void markComplete() const;

        //- The step index of time directory t, from its uniform/time; a
        //  FatalIOError naming the file if it is missing or damaged
        label readTimeIndex(const instant& t) const;

        //- On a restart, go back from a time directory that a kill cut
        //  short (not marked complete) to the last complete one, or to the
        //  start time; check the index of the time started from
        void startFromCompleteTime();


public:

    // Constructors

        //- Read the modules dictionary of controlDict and construct them
        explicit solverModuleList(Time& runTime);


    //- Destructor
    ~solverModuleList()
    {
        if (active_ == this)
        {
            active_ = nullptr;
        }
    }


    // Member Functions

        //- Advance every module by one step (runTime already moved)
        void evolve();

        //- Write at write times, and write and end once any process caught
        //  SIGINT or SIGTERM (a second signal stops at once); each time
        //  directory marked complete once every module has written
        void write();

        //- Print a progress line every reportInterval steps and at the end
        void report() const;

        //- Finish every module (after the last step), writing the end
        //  time if the last step was not a write time
        void end();

        //- The modules
        const PtrList<solverModule>& modules() const
        {
            return modules_;
        }

        //- Re-run the function objects on the selected written times
        void postProcess(const argList& args);

        //- Fatal error if an enabled function object of controlDict
        //  was not constructed (OpenFOAM only warns)
        void checkFunctionObjects() const;

        //- See solverModule::stopAtLastGoodState
        [[noreturn]] void stopAtLastGoodState(const string& message);

        //- The list of the run (nullptr outside one)
        static solverModuleList* active() { return active_; }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
