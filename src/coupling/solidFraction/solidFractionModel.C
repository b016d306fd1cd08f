/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "solidFractionModel.H"
#include "inputChecks.H"

namespace Foam
{
namespace coupling
{
    defineTypeNameAndDebug(solidFractionModel, 0);
    defineRunTimeSelectionTable(solidFractionModel, dictionary);
}
}


Foam::autoPtr<Foam::coupling::solidFractionModel>
Foam::coupling::solidFractionModel::New(const dictionary& dict)
{
    const word modelType =
        inputChecks::getChoice
        (
            dict,
            "solidFraction",
            dictionaryConstructorTablePtr_->sortedToc(),
            "planeCut"
        );

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);
    return cstrIter()(dict.subOrEmptyDict(modelType + "Coeffs"));
}


// ************************************************************************* //
