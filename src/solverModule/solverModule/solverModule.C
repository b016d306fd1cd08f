/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "solverModule.H"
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
