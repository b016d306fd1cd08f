/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "solverModule.H"
#include "inputChecks.H"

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


// ************************************************************************* //
