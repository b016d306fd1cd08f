/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "contactModel.H"
#include "inputChecks.H"
#include "mathematicalConstants.H"
#include <omp.h>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace dem
{
    defineTypeNameAndDebug(contactModel, 0);
    defineRunTimeSelectionTable(contactModel, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::dem::contactModel::contactModel
(
    const dictionary& dict,
    const boxDomain&
)
:
    dict_(dict),
    clip_(dict.getOrDefault<bool>("clipNormalForce", false))
{}


// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::dem::contactModel> Foam::dem::contactModel::New
(
    const dictionary& particlesDict,
    const boxDomain& domain
)
{
    if (!particlesDict.isDict("contactModel"))
    {
        FatalIOErrorInFunction(particlesDict)
            << "Missing sub-dictionary 'contactModel' in "
            << particlesDict.name() << nl
            << "    e.g. contactModel { type linear; kn 1000; restitution 0.7;"
            << " mu 0.5; }" << nl
            << "    Models: " << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }
    const dictionary& dict = particlesDict.subDict("contactModel");

    if (!dict.found("type"))
    {
        FatalIOErrorInFunction(dict)
            << "Missing entry 'type' in " << dict.name() << nl
            << "    Models: " << dictionaryConstructorTablePtr_->sortedToc()
            << exit(FatalIOError);
    }
    const word modelType(dict.get<word>("type"));

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            dict,
            "contactModel",
            modelType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return cstrIter()(dict, domain);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::dem::contactModel::forces(contactData& s) const
{
    const int nT = s.threadStart->size() - 1;
    prepare(nT, s.nWalls);

    #pragma omp parallel num_threads(nT)
    {
        const int t = omp_get_thread_num();
        threadForces(s, t);
        #pragma omp barrier
        applySpills(s, t);
    }

    mergeStatistics(s);
}


// * * * * * * * * * * * * * * * Helper Functions * * * * * * * * * * * * * //

const Foam::dictionary& Foam::dem::parameterDict
(
    const dictionary& modelDict,
    const dictionary* wallDict,
    const word& key
)
{
    if (wallDict && wallDict->found(key, keyType::LITERAL))
    {
        return *wallDict;
    }
    return modelDict;
}


const Foam::dictionary* Foam::dem::wallContactDict
(
    const dictionary& modelDict,
    const boxDomain& domain,
    const label wallI
)
{
    const dictionary* wc = modelDict.findDict("wallContact", keyType::LITERAL);
    if (!wc)
    {
        return nullptr;
    }
    wordList names(domain.walls().size());
    forAll(names, wi)
    {
        names[wi] = domain.walls()[wi].name;
    }
    for (const entry& e : *wc)
    {
        if (!e.isDict() || !names.found(e.keyword()))
        {
            inputChecks::fatal
            (
                *wc, e.keyword(),
                "'" + e.keyword() + "' in wallContact is not a wall of the"
                " box with its contact parameters { ... }.\n    Walls: "
              + inputChecks::listText(names)
            );
        }
    }
    return wc->findDict(domain.walls()[wallI].name, keyType::LITERAL);
}


Foam::scalar Foam::dem::dampingRatio(const scalar e)
{
    const scalar l = std::log(e);
    return -l/std::sqrt(sqr(constant::mathematical::pi) + l*l);
}


// ************************************************************************* //
