/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "lubricationModel.H"
#include "inputChecks.H"

namespace Foam
{
namespace coupling
{
    defineTypeNameAndDebug(lubricationModel, 0);
    defineRunTimeSelectionTable(lubricationModel, dictionary);
}
}


Foam::autoPtr<Foam::coupling::lubricationModel>
Foam::coupling::lubricationModel::New
(
    const dictionary& dict,
    const scalar mu,
    const scalar dx
)
{
    word modelType("none");
    dictionary coeffs;
    if (dict.isDict("lubrication"))
    {
        coeffs = dict.subDict("lubrication");
        modelType = inputChecks::get<word>(coeffs, "type");
    }
    else
    {
        modelType = dict.getOrDefault<word>("lubrication", "none");
    }

    if (modelType == "none")
    {
        return nullptr;
    }

    auto cstrIter = dictionaryConstructorTablePtr_->cfind(modelType);
    if (!cstrIter.found())
    {
        wordList valid(dictionaryConstructorTablePtr_->sortedToc());
        valid.append("none");
        inputChecks::fatal
        (
            dict, "lubrication",
            "Unknown lubrication model " + modelType
          + "\n    Valid models: " + inputChecks::listText(valid)
        );
    }
    return cstrIter()(coeffs, mu, dx);
}


// ************************************************************************* //
