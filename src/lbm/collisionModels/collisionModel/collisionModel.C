/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "collisionModel.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace lbm
{
    defineTypeNameAndDebug(collisionModel, 0);
    defineRunTimeSelectionTable(collisionModel, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::lbm::collisionModel::collisionModel(const dictionary& coeffs)
:
    coeffs_(coeffs)
{}


// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::lbm::collisionModel>
Foam::lbm::collisionModel::New(const dictionary& fluidDict)
{
    word modelType;
    dictionary coeffs;

    if (fluidDict.isDict("collision"))
    {
        coeffs = fluidDict.subDict("collision");
        modelType = coeffs.get<word>("type");
    }
    else
    {
        modelType = fluidDict.getOrDefault<word>("collision", "TRT");
        coeffs = fluidDict.subOrEmptyDict(modelType + "Coeffs");
        coeffs.name() = fluidDict.name() + '/' + modelType + "Coeffs";
    }

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);

    if (!cstrIter.found())
    {
        FatalIOErrorInLookup
        (
            fluidDict,
            "collision",
            modelType,
            *dictionaryConstructorTablePtr_
        ) << exit(FatalIOError);
    }

    return cstrIter()(coeffs);
}


// ************************************************************************* //
