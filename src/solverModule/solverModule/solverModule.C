/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "solverModule.H"
#include "Pstream.H"
#include "solverModuleList.H"
#include "inputChecks.H"
#include "OFstream.H"
#include "IFstream.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(solverModule, 0);
    defineRunTimeSelectionTable(solverModule, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::solverModule::solverModule
(
    const word& name,
    Time& runTime,
    const dictionary& moduleDict
)
:
    regIOobject
    (
        IOobject
        (
            name,
            runTime.timeName(),
            runTime,
            IOobject::NO_READ,
            IOobject::AUTO_WRITE
        )
    ),
    runTime_(runTime),
    moduleDict_(moduleDict),
    dict_
    (
        IOobject
        (
            moduleDict.getOrDefault<word>("dictionary", name + "Properties"),
            runTime.constant(),
            runTime,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    ),
    driver_()
{}


// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::solverModule> Foam::solverModule::New
(
    const word& name,
    Time& runTime,
    const dictionary& moduleDict
)
{
    const word moduleType(moduleDict.getOrDefault<word>("type", name));

    auto cstrIter = dictionaryConstructorTablePtr_
      ? dictionaryConstructorTablePtr_->cfind(moduleType)
      : dictionaryConstructorTable::const_iterator();

    if (!dictionaryConstructorTablePtr_ || !cstrIter.found())
    {
        FatalIOErrorInFunction(moduleDict)
            << "Unknown module type " << moduleType
            << " for module " << name << nl << nl
            << "Valid module types (registered by the libraries loaded): "
            << inputChecks::listText
               (
                   dictionaryConstructorTablePtr_
                 ? dictionaryConstructorTablePtr_->sortedToc()
                 : wordList()
               ).c_str()
            << nl
            << "Check the 'type' and 'libs' entries of module " << name
            << exit(FatalIOError);
    }

    return cstrIter()(name, runTime, moduleDict);
}


// * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * * //

Foam::fileName Foam::solverModule::statePath(const word& file) const
{
    return runTime_.timePath()/name()/file;
}


void Foam::solverModule::refuseOtherRunsStates(const word& file) const
{
    // The other kind of run's states: the root case's time directories
    // for a parallel run, processor0's for a serial one
    const bool parallel = Pstream::parRun();
    const fileName other
    (
        parallel ? runTime_.globalPath() : runTime_.path()/"processor0"
    );
    if (!isDir(other))
    {
        return;
    }

    for (const instant& t : TimePaths::findTimes(other, runTime_.constant()))
    {
        const fileName state(other/t.name()/name()/file);
        if (t.value() < runTime_.value() || !isFile(state))
        {
            continue;
        }
        FatalErrorInFunction
            << "The case holds a " << (parallel ? "serial" : "parallel")
            << " run's state " << state << ", and this "
            << (parallel ? "parallel" : "serial") << " run starts from the"
            << " start time " << runTime_.timeName() << " without it." << nl
            << "    Convert it first: "
            << (
                   parallel
                 ? "decomposeState (the serial state into processor*/"
                   " for system/decomposeParDict), then rerun; or continue"
                   " it with a serial run (lbmDemFoam), or remove the root"
                   " case's time directories after the start time to start"
                   " over in parallel"
                 : "decomposeState -reconstruct (the processors' state"
                   " into the case), then rerun; or continue it in"
                   " parallel (mpirun -np N lbmDemFoam -parallel, N as in"
                   " system/decomposeParDict), or remove the processor*"
                   " directories to start over serially"
               )
            << exit(FatalError);
    }
}


void Foam::solverModule::writeStateFile
(
    const word& file,
    const word& className,
    const std::function<void(Ostream&)>& write
) const
{
    const fileName path(statePath(file));
    mkDir(path.path());

    const fileName tmp(path + ".tmp");
    {
        OFstream os(tmp, IOstream::BINARY);
        IOobject io(file, runTime_.timeName(), name(), runTime_);
        io.writeHeader(os, className);
        write(os);
        if (!os.good())
        {
            FatalErrorInFunction
                << "Cannot write " << tmp << exit(FatalError);
        }
    }
    Foam::mv(tmp, path);
}


void Foam::solverModule::readStateFile
(
    const word& file,
    const std::function<void(Istream&)>& read,
    const string& cannotOpen,
    const string& noHeader
) const
{
    const fileName path(statePath(file));

    IFstream is(path, IOstream::BINARY);
    if (!is.good())
    {
        FatalIOErrorInFunction(is)
            << cannotOpen.c_str() << path << exit(FatalIOError);
    }

    IOobject io(file, runTime_.timeName(), name(), runTime_);
    if (!io.readHeader(is))
    {
        FatalIOErrorInFunction(is)
            << noHeader.c_str() << path << exit(FatalIOError);
    }

    read(is);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::solverModule::writeObject
(
    IOstream::streamFormat,
    IOstream::versionNumber,
    IOstream::compressionType,
    const bool
) const
{
    return writeState();
}


void Foam::solverModule::stopAtLastGoodState(const string& message)
{
    if (solverModuleList::active())
    {
        solverModuleList::active()->stopAtLastGoodState(message);
    }
    FatalErrorInFunction << message.c_str() << exit(FatalError);
    std::abort();
}


// ************************************************************************* //
