/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later (this file is part of lbmDemFoam, which links
  OpenFOAM)
-------------------------------------------------------------------------------
Class
    Foam::solverModule

Description
    Abstract base of the physics modules that the host application
    lbmDemFoam runs: the lattice-Boltzmann fluid, the DEM particles and their
    coupling. A case lists its modules in system/controlDict; each is
    constructed by run-time selection from the library that registers it,
    so the host links no physics code.

    A module is a regIOobject registered in the Time object registry under
    its name: function objects find it there, and Time::write() calls
    writeObject() at write times, which writes the module state (restart
    data and visualisation files).

    The base owns what every module repeats: its input dict(), read from
    constant/<name>Properties (or the file named by 'dictionary'), and its
    binary state files <time>/<name>/<file>: writeStateFile() writes one
    into <file>.tmp and renames it, so that an interrupted write never
    replaces a good state; readStateFile() reads one back, its FoamFile
    header checked.

    One step of the host:
    \verbatim
        ++runTime;
        for each module: module.evolve();   // in the order of the list
        runTime.write();
    \endverbatim

Usage
    In system/controlDict:
    \verbatim
    modules
    {
        fluid                   // module name (and default type)
        {
            type    fluid;      // optional, defaults to the name
            libs    (LBM);      // libraries to load: LBM or "libLBM.so"
            dictionary fluidProperties; // optional, in constant/
        }
    }
    \endverbatim

    \table
        Property   | Description                      | Required | Default
        type       | module type registered by a library | no  | entry name
        libs       | libraries that register the type | yes |
        dictionary | the module's input, in constant/ | no  | <name>Properties
    \endtable

SourceFiles
    solverModule.C

\*---------------------------------------------------------------------------*/

#ifndef solverModule_H
#define solverModule_H

#include "regIOobject.H"
#include "IOdictionary.H"
#include "Time.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include <functional>

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class solverModule Declaration
\*---------------------------------------------------------------------------*/

class solverModule
:
    public regIOobject
{
protected:

    // Protected Data

        //- The run time (non-const: a module may set the time step)
        Time& runTime_;

        //- The module entry in controlDict (type, libs, options)
        const dictionary moduleDict_;

        //- The module's input: constant/<name>Properties, or the file
        //  named by 'dictionary' in the module entry
        IOdictionary dict_;

        //- Name of the module that advances this one (a coupling), or
        //  empty: the host then leaves evolve() to that module
        word driver_;


    // Protected Member Functions

        //- Path of a state file of the current time: <time>/<name>/<file>
        fileName statePath(const word& file) const;

        //- For a module that starts without a state of its own: refuse if
        //  the case holds, from the start time on, the state file of a run
        //  of the other kind (serial states in the root case for a
        //  parallel run, processor*/ states for a serial one), which would
        //  otherwise be silently left behind
        void refuseOtherRunsStates(const word& file) const;

        //- Write the state file <file> of the current time in binary, with
        //  a FoamFile header of class className: into <file>.tmp, checked,
        //  then renamed, so that an interrupted write never replaces a good
        //  state. A fatal error if the stream fails.
        void writeStateFile
        (
            const word& file,
            const word& className,
            const std::function<void(Ostream&)>& write
        ) const;

        //- Read the state file <file> of the current time (binary): open
        //  it, check its FoamFile header, then read. A FatalIOError
        //  "<cannotOpen><path>" if it cannot be opened, "<noHeader><path>"
        //  if it has no header.
        void readStateFile
        (
            const word& file,
            const std::function<void(Istream&)>& read,
            const string& cannotOpen = "Cannot open ",
            const string& noHeader = "No FoamFile header in "
        ) const;


public:

    //- Runtime type information
    TypeName("solverModule");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            solverModule,
            dictionary,
            (
                const word& name,
                Time& runTime,
                const dictionary& moduleDict
            ),
            (name, runTime, moduleDict)
        );


    // Constructors

        //- Construct, register in the Time registry under name and read
        //  the module's input dictionary
        solverModule
        (
            const word& name,
            Time& runTime,
            const dictionary& moduleDict
        );


    //- Select from the controlDict entry (type defaults to name)
    static autoPtr<solverModule> New
    (
        const word& name,
        Time& runTime,
        const dictionary& moduleDict
    );


    //- The module of type ModuleType registered under name in the Time
    //  registry; a fatal error, naming the function object user and the
    //  modules of that type there, if the case does not run it
    template<class ModuleType>
    static const ModuleType& lookup
    (
        const objectRegistry& registry,
        const word& name,
        const word& user
    )
    {
        if (!registry.foundObject<ModuleType>(name))
        {
            FatalErrorInFunction
                << "Function object " << user << " needs the "
                << ModuleType::typeName << " module '" << name
                << "', which the case does not run." << nl
                << "    Modules of type " << ModuleType::typeName
                << " registered: " << registry.sortedNames<ModuleType>()
                << nl << "    Set 'module' to one of them"
                << exit(FatalError);
        }
        return registry.lookupObject<ModuleType>(name);
    }


    //- Destructor
    virtual ~solverModule() = default;


    // Member Functions

        //- The run time
        const Time& runTime() const
        {
            return runTime_;
        }

        //- The module's input dictionary
        const IOdictionary& dict() const
        {
            return dict_;
        }

        //- The time step the module wants (s)
        virtual scalar deltaT() const = 0;

        //- True if deltaT() is the only step the module can take
        //  (e.g. the lattice time step); false if it is an upper bound
        //  (e.g. a DEM step that can be sub-cycled)
        virtual bool fixedDeltaT() const
        {
            return false;
        }

        //- Told the step the host will take (the module may sub-cycle)
        virtual void setDeltaT(const scalar deltaT)
        {}

        //- Advance the module from t - deltaT to t (runTime already moved)
        virtual void evolve() = 0;

        //- Append the module's watched quantities to a progress line
        virtual void report(Ostream& os) const
        {}

        //- Load the state of the current time directory (-postProcess).
        //  Returns false if that time holds no state of this module.
        virtual bool readState() = 0;

        //- Write the module state into the current time directory
        virtual bool writeState() const = 0;

        //- Called once after the last step (summaries, files to close)
        virtual void end()
        {}

        // The watchdog (orchestrated by solverModuleList: every module's
        // snapshot is taken at the same step, after all passed checkState)

            //- Steps between snapshots the module asks for (0: none)
            virtual label snapshotInterval() const
            {
                return 0;
            }

            //- What is wrong with the current state (the watchdog's message
            //  after "Watchdog: "), empty if nothing
            virtual string checkState() const
            {
                return string();
            }

            //- Whether the current state may replace the last snapshot:
            //  not during a tolerated excursion (checkState found nothing
            //  to stop for, but the state is not a good one to go back to)
            virtual bool snapshotReady() const
            {
                return true;
            }

            //- Keep a copy of the current state
            virtual void snapshot()
            {}

            //- Go back to the copy kept by snapshot()
            virtual void restoreSnapshot()
            {}

            //- Stop the run (fatal error with message, the reason and the
            //  fix): every module goes back to the snapshot of the last
            //  step at which all passed their checks, written as a time
            //  directory unless it is the start time, whose inputs are
            //  left as they were, so that the case reruns as it is
            [[noreturn]] static void stopAtLastGoodState
            (
                const string& message
            );

        //- Hand the stepping of this module to another (a coupling that
        //  orders the steps of the modules it couples)
        void setDriver(const word& driverName)
        {
            driver_ = driverName;
        }

        //- The module that steps this one (empty: the host does)
        const word& driver() const
        {
            return driver_;
        }


        // regIOobject

            //- No single-stream representation; see writeState()
            virtual bool writeData(Ostream&) const
            {
                return true;
            }

            //- Write the module state at write times
            virtual bool writeObject
            (
                IOstream::streamFormat fmt,
                IOstream::versionNumber ver,
                IOstream::compressionType cmp,
                const bool valid
            ) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
