/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "solverModuleList.H"
#include "Pstream.H"
#include "OFstream.H"
#include "IFstream.H"
#include "argList.H"
#include "timeSelector.H"
#include "functionObjectList.H"
#include "dlLibraryTable.H"
#include "OSspecific.H"
#include "fileNameList.H"
#include "IOmanip.H"
#include "inputChecks.H"
#include <csignal>
#include <link.h>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

// "LBM" -> "libLBM.so"; "libLBM.so" and paths unchanged
Foam::fileName libraryFileName(const Foam::word& name)
{
    if (name.hasExt() || name.find('/') != std::string::npos)
    {
        return Foam::fileName(name);
    }
    return Foam::fileName("lib" + name + ".so");
}


// Libraries of the project that a case could name, as "(a b c)"
std::string availableLibraries()
{
    Foam::wordList libs;
    const Foam::fileName dir(Foam::getEnv("FOAM_USER_LIBBIN"));
    if (!dir.empty())
    {
        for (const Foam::fileName& f : Foam::readDir(dir, Foam::fileName::FILE))
        {
            if (f.hasExt("so"))
            {
                libs.append(f.name());
            }
        }
    }
    Foam::sort(libs);
    return Foam::inputChecks::listText(libs);
}


// Shared objects of this process that live in FOAM_USER_LIBBIN
int collectProjectLibrary(dl_phdr_info* info, size_t, void* data)
{
    auto& names = *static_cast<Foam::wordList*>(data);
    const std::string path(info->dlpi_name ? info->dlpi_name : "");
    const std::string dir(Foam::getEnv("FOAM_USER_LIBBIN"));
    if (!dir.empty() && path.compare(0, dir.size(), dir) == 0)
    {
        names.append(Foam::fileName(path).name());
    }
    return 0;
}


volatile std::sig_atomic_t interruptSignal = 0;

extern "C" void onInterrupt(int sig)
{
    interruptSignal = sig;

    // A second signal terminates as usual
    std::signal(sig, SIG_DFL);
}

} // End anonymous namespace


// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

Foam::solverModuleList* Foam::solverModuleList::active_ = nullptr;


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::solverModuleList::loadLibraries
(
    const word& name,
    const dictionary& moduleDict
)
{
    const entry* libsEntry = moduleDict.findEntry("libs", keyType::LITERAL);

    if (!libsEntry)
    {
        FatalIOErrorInFunction(moduleDict)
            << "Module " << name << " has no 'libs' entry" << nl
            << "    Name the libraries that register it, e.g. libs (LBM);"
            << nl << "    Available libraries: " << availableLibraries().c_str()
            << exit(FatalIOError);
    }

    const wordList libs(libsEntry->stream());

    for (const word& lib : libs)
    {
        const fileName libName(libraryFileName(lib));

        if (!runTime_.libs().open(libName, false))
        {
            std::string message;
            void* handle = Foam::dlOpen(libName, message);
            if (handle)
            {
                Foam::dlClose(handle);
            }

            FatalIOErrorInFunction(moduleDict)
                << "Cannot load library " << libName.c_str()
                << " for module " << name << nl
                << "    " << message.c_str() << nl
                << "    Available libraries in FOAM_USER_LIBBIN ("
                << getEnv("FOAM_USER_LIBBIN").c_str() << "):" << nl
                << "    " << availableLibraries().c_str() << nl
                << "    Build them with ./Allwmake and source etc/bashrc"
                << exit(FatalIOError);
        }
    }
}


void Foam::solverModuleList::setDeltaT()
{
    scalar fixedDt = -1;
    word fixedName;
    scalar maxDt = GREAT;

    for (const solverModule& m : modules_)
    {
        const scalar dt = m.deltaT();

        if (m.fixedDeltaT())
        {
            if (fixedDt > 0 && mag(dt - fixedDt) > 1e-12*fixedDt)
            {
                FatalErrorInFunction
                    << "Modules " << fixedName << " and " << m.name()
                    << " each need a fixed time step, and these differ: "
                    << fixedDt << " s and " << dt << " s" << nl
                    << exit(FatalError);
            }
            fixedDt = dt;
            fixedName = m.name();
        }
        else
        {
            maxDt = min(maxDt, dt);
        }
    }

    const scalar dt = (fixedDt > 0 ? fixedDt : maxDt);

    if (!(dt > 0) || dt >= GREAT)
    {
        FatalErrorInFunction
            << "No module sets a time step" << exit(FatalError);
    }

    runTime_.setDeltaT(dt, false);

    for (solverModule& m : modules_)
    {
        m.setDeltaT(dt);
    }

    Info<< "Time step deltaT = " << dt << " s (set by the modules;"
        << " the deltaT of controlDict is not used)" << nl;

    const scalar nSteps =
        (runTime_.endTime().value() - runTime_.value())/dt;

    // The step index is a label: a run it cannot count is refused
    if (!(nSteps < 0.5*labelMax))
    {
        OStringStream os;
        os  << "endTime " << runTime_.endTime().value() << " s is "
            << nSteps << " steps of deltaT = " << dt << " s, more than a"
            << " run can count (" << label(0.5*labelMax) << ")." << nl
            << "    A value that works: endTime "
            << runTime_.value() + 1000*dt << " (1000 steps)";
        inputChecks::fatal(runTime_.controlDict(), "endTime", os.str());
    }

    Info<< "Steps to endTime " << runTime_.endTime().value() << " s: "
        << label(nSteps + 0.5) << nl << endl;

    if (reportInterval_ <= 0)
    {
        reportInterval_ = max(label(1), label(nSteps/20 + 0.5));
    }
}


void Foam::solverModuleList::printProgress() const
{
    const label steps = runTime_.timeIndex() - startIndex_;
    const scalar elapsed = clock_.elapsedTime();
    const scalar t0 = runTime_.startTime().value();
    const scalar t1 = runTime_.endTime().value();
    const scalar progress =
        (t1 > t0 ? (runTime_.value() - t0)/(t1 - t0) : 1);
    const scalar eta =
        (progress > SMALL ? elapsed*(1 - progress)/progress : 0);

    Info<< "Step " << runTime_.timeIndex()
        << "  t = " << runTime_.timeName() << " s"
        << "  (" << setprecision(3) << 100*progress << "%)"
        << "  elapsed " << elapsed << " s"
        << "  left " << eta << " s"
        << "  (" << steps << " steps)" << setprecision(6);

    for (const solverModule& m : modules_)
    {
        Info<< nl << "    " << m.name() << ": ";
        m.report(Info);
    }
    Info<< endl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::solverModuleList::solverModuleList(Time& runTime)
:
    runTime_(runTime),
    modules_(),
    reportInterval_
    (
        runTime.controlDict().getOrDefault<label>("reportInterval", 0)
    ),
    clock_(),
    startIndex_(runTime.timeIndex()),
    checkedFunctionObjects_(false),
    timeOrigin_(0),
    snapshotInterval_(0),
    snapshotTime_(runTime.value()),
    snapshotIndex_(runTime.timeIndex())
{
    const dictionary& controlDict = runTime.controlDict();
    const dictionary* modulesDict = controlDict.findDict("modules");

    startFromCompleteTime();
    startIndex_ = runTime_.timeIndex();

    if (!modulesDict || modulesDict->empty())
    {
        FatalIOErrorInFunction(controlDict)
            << "No 'modules' dictionary in " << controlDict.name() << nl
            << "    A case lists the modules it runs, e.g." << nl
            << "    modules { fluid { type fluid; libs (LBM); } }" << nl
            << "    Available libraries: " << availableLibraries().c_str()
            << exit(FatalIOError);
    }

    // Load every library first: a coupling module looks up the others
    for (const entry& e : *modulesDict)
    {
        if (!e.isDict())
        {
            FatalIOErrorInFunction(*modulesDict)
                << "Entry " << e.keyword() << " of 'modules' is not a"
                << " dictionary; each module is name { type ...; libs (...); }"
                << exit(FatalIOError);
        }
        loadLibraries(e.keyword(), e.dict());
    }

    for (const entry& e : *modulesDict)
    {
        Info<< "Module " << e.keyword() << nl;
        modules_.append(solverModule::New(e.keyword(), runTime, e.dict()).ptr());
        Info<< endl;
    }

    setDeltaT();

    const scalar dt = runTime_.deltaTValue();
    timeOrigin_ = runTime_.value() - runTime_.timeIndex()*dt;
    // A run that started at 0 (time names round the restart value)
    if (mag(timeOrigin_) < 0.5*dt)
    {
        timeOrigin_ = 0;
    }

    // The watchdog's snapshots: as often as the most demanding module asks,
    // the first of the start state
    for (const solverModule& m : modules_)
    {
        const label n = m.snapshotInterval();
        if (n > 0)
        {
            snapshotInterval_ =
                snapshotInterval_ > 0 ? min(snapshotInterval_, n) : n;
        }
    }
    active_ = this;
    snapshot();

    // Write the state and stop on Ctrl-C or a kill, instead of losing it
    std::signal(SIGINT, onInterrupt);
    std::signal(SIGTERM, onInterrupt);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::solverModuleList::evolve()
{
    runTime_.setTime
    (
        timeOrigin_ + runTime_.timeIndex()*runTime_.deltaTValue(),
        runTime_.timeIndex()
    );

    if (!checkedFunctionObjects_)
    {
        checkFunctionObjects();
        checkedFunctionObjects_ = true;

        // What the case made this process load (a fluid-only case loads no
        // DEM code, a dry granular case no fluid code)
        wordList libs;
        dl_iterate_phdr(collectProjectLibrary, &libs);
        Foam::sort(libs);
        Info<< "Project libraries loaded: "
            << inputChecks::listText(libs).c_str() << nl << endl;
    }

    for (solverModule& m : modules_)
    {
        if (m.driver().empty())
        {
            m.evolve();
        }
    }

    const label steps = runTime_.timeIndex() - startIndex_;
    if (snapshotInterval_ > 0 && steps % snapshotInterval_ == 0)
    {
        snapshot();
    }
}


void Foam::solverModuleList::snapshot()
{
    if (snapshotInterval_ <= 0)
    {
        return;
    }
    bool ready = true;
    for (const solverModule& m : modules_)
    {
        const string problem(m.checkState());
        if (!problem.empty())
        {
            stopAtLastGoodState("Watchdog: " + problem);
        }
        ready = ready && m.snapshotReady();
    }
    if (!ready)
    {
        // The last snapshot stays the one to go back to
        return;
    }
    for (solverModule& m : modules_)
    {
        m.snapshot();
    }
    snapshotTime_ = runTime_.value();
    snapshotIndex_ = runTime_.timeIndex();
}


void Foam::solverModuleList::stopAtLastGoodState(const string& message)
{
    fileName written;
    if (snapshotInterval_ > 0 && snapshotIndex_ != startIndex_)
    {
        // Every module at the same step, as a regular time directory
        // (uniform/time included), so that startFrom latestTime continues
        // from it
        for (solverModule& m : modules_)
        {
            m.restoreSnapshot();
        }
        runTime_.setTime(snapshotTime_, snapshotIndex_);
        runTime_.writeNow();
        markComplete();
        written = runTime_.timePath();
    }

    FatalError
        << message.c_str() << nl;
    if (written.size())
    {
        FatalError
            << "    The last state that passed the checks of every module"
            << " (t = " << snapshotTime_ << " s, step " << snapshotIndex_
            << ") is written to " << written << nl;
    }
    else
    {
        FatalError
            << "    No state after the start passed the checks"
            << " (snapshotInterval): nothing is written, the start time's"
            << " inputs are as they were" << nl;
    }
    FatalError << exit(FatalError);
    std::abort();   // (exit throws or ends the process)
}


void Foam::solverModuleList::write()
{
    // In a parallel run every process stops at the same step (mpirun
    // passes the signal on to each, not at the same instant): the signal
    // one process caught is reported by the master, which may not have
    // caught it yet
    label sig = interruptSignal;
    if (Pstream::parRun())
    {
        reduce(sig, maxOp<label>());
    }
    if (sig)
    {
        static bool reported = false;
        if (!reported)
        {
            Info<< nl << "Signal " << sig
                << " caught: writing the current state and stopping"
                << nl << endl;
            reported = true;
        }
        runTime_.writeAndEnd();
    }
    else
    {
        runTime_.write();
    }
    if (runTime_.writeTime())
    {
        markComplete();
    }
}


void Foam::solverModuleList::markComplete() const
{
    OFstream os(runTime_.timePath()/"uniform"/"complete");
    os  << "// every module has written this time (index "
        << runTime_.timeIndex() << ")" << nl;
}


Foam::label Foam::solverModuleList::readTimeIndex(const instant& t) const
{
    const fileName path(runTime_.path()/t.name()/"uniform"/"time");
    IFstream is(path);
    if (!is.good())
    {
        FatalIOErrorInFunction(is)
            << "Cannot open " << path << " (the time and step index of a"
            << " restart)" << exit(FatalIOError);
    }
    IOobject io("time", t.name(), "uniform", runTime_);
    if (!io.readHeader(is))
    {
        FatalIOErrorInFunction(is)
            << "No FoamFile header in " << path << ": the file is damaged."
            << nl << "    Restart from an earlier time directory, or delete"
            << " this one" << exit(FatalIOError);
    }
    const dictionary dict(is);
    const label index = dict.get<label>("index");
    const scalar value = dict.get<scalar>("value");
    if (index < 0 || mag(value - t.value()) > 1e-6*mag(t.value()) + VSMALL)
    {
        FatalIOErrorInFunction(dict)
            << "Time " << value << " with index " << index << " does not"
            << " belong to time directory " << t.name() << ": the file is"
            << " damaged." << nl << "    Restart from an earlier time"
            << " directory, or delete this one" << exit(FatalIOError);
    }
    return index;
}


void Foam::solverModuleList::startFromCompleteTime()
{
    const scalar start =
        runTime_.controlDict().getOrDefault<scalar>("startTime", 0);
    // (the start time's directory holds inputs, not a run's state)
    auto afterStart = [&](const instant& t)
    {
        return t.value() > start*(1 + 1e-12) + VSMALL;
    };
    auto complete = [&](const instant& t)
    {
        return
            !afterStart(t)
         || isFile(runTime_.path()/t.name()/"uniform"/"complete");
    };

    const instantList times(runTime_.times());
    const instant now(runTime_.value(), runTime_.timeName());
    if (complete(now))
    {
        if (afterStart(now))
        {
            // A restart: the time's index must be that of its uniform/time
            const label index = readTimeIndex(now);
            if (index != runTime_.timeIndex())
            {
                runTime_.setTime(now, index);
            }
        }
        return;
    }
    for (label i = times.size() - 1; i >= 0; --i)
    {
        if (times[i].value() < now.value() && complete(times[i]))
        {
            WarningInFunction
                << "Time directory " << now.name() << " is incomplete (a"
                << " run stopped while writing it, no uniform/complete):"
                << " starting from " << times[i].name() << " instead"
                << endl;
            runTime_.setTime
            (
                times[i],
                afterStart(times[i]) ? readTimeIndex(times[i]) : 0
            );
            return;
        }
    }
}


void Foam::solverModuleList::report() const
{
    const label steps = runTime_.timeIndex() - startIndex_;
    const bool last = !(runTime_.value() < runTime_.endTime().value()
        - 0.5*runTime_.deltaTValue());

    if (last || steps % reportInterval_ == 0)
    {
        printProgress();
    }
}


void Foam::solverModuleList::end()
{
    // The end of a run restarted off its write schedule (from a watchdog's
    // last good state, which the schedule counts from) is no write time of
    // it: written here, so that every run leaves its end
    if (runTime_.timeIndex() > startIndex_ && !runTime_.writeTime())
    {
        runTime_.writeNow();
        markComplete();
        Info<< "Wrote the end time " << runTime_.timeName()
            << " (not on the write schedule)" << nl;
    }

    for (solverModule& m : modules_)
    {
        m.end();
    }
}


void Foam::solverModuleList::checkFunctionObjects() const
{
    const dictionary* functionsDict =
        runTime_.controlDict().findDict("functions");

    if (!functionsDict)
    {
        return;
    }

    wordHashSet constructed;
    const functionObjectList& functions = runTime_.functionObjects();
    forAll(functions, i)
    {
        constructed.insert(functions[i].name());
    }

    for (const entry& e : *functionsDict)
    {
        if
        (
            e.isDict()
         && e.dict().getOrDefault<bool>("enabled", true)
         && !constructed.found(e.keyword())
        )
        {
            FatalIOErrorInFunction(e.dict())
                << "Function object " << e.keyword()
                << " could not be constructed (see the warning above):"
                << " check its 'type' and 'libs' entries" << nl
                << "    Available libraries: " << availableLibraries().c_str()
                << exit(FatalIOError);
        }
    }
}


void Foam::solverModuleList::postProcess(const argList& args)
{
    instantList timeDirs = timeSelector::select0(runTime_, args);

    functionObjectList& functions =
        runTime_.functionObjects();
    functions.on();
    functions.read();
    checkFunctionObjects();

    forAll(timeDirs, timei)
    {
        runTime_.setTime(timeDirs[timei], timei);

        Info<< "Time = " << runTime_.timeName() << endl;

        bool found = false;
        for (solverModule& m : modules_)
        {
            found = m.readState() || found;
        }

        if (!found)
        {
            Info<< "    no module state in " << runTime_.timeName()
                << ", skipped" << nl << endl;
            continue;
        }

        functions.execute();
        Info<< endl;
    }

    functions.end();
}


// ************************************************************************* //
