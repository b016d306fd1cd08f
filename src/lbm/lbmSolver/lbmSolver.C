/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "lbmSolver.H"
#include "inputChecks.H"
#include "OStringStream.H"
#include "HashSet.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace lbm
{
    defineTypeNameAndDebug(lbmSolver, 0);
    defineRunTimeSelectionTable(lbmSolver, domain);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::lbm::lbmSolver::lbmSolver
(
    const latticeDomain& domain,
    const List<vector>& wallU,
    const relaxationRates<scalar>& rates,
    const vector& force
)
:
    domain_(domain),
    wallU_(wallU),
    rates_(rates),
    force_(force)
{
    if (wallU_.size() != domain_.walls().size())
    {
        FatalErrorInFunction
            << "Need one lattice velocity per wall" << abort(FatalError);
    }
}


// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::wordList Foam::lbm::lbmSolver::lattices()
{
    wordHashSet names;
    for (const word& key : domainConstructorTablePtr_->sortedToc())
    {
        names.insert(key.substr(0, key.find('-')));
    }
    return names.sortedToc();
}


Foam::wordList Foam::lbm::lbmSolver::precisions()
{
    wordHashSet names;
    for (const word& key : domainConstructorTablePtr_->sortedToc())
    {
        names.insert(key.substr(key.find('-') + 1));
    }
    return names.sortedToc();
}


Foam::autoPtr<Foam::lbm::lbmSolver> Foam::lbm::lbmSolver::New
(
    const word& lattice,
    const word& precision,
    const latticeDomain& domain,
    const List<vector>& wallU,
    const relaxationRates<scalar>& rates,
    const vector& force,
    const dictionary& dict
)
{
    auto cstrIter = domainConstructorTablePtr_->cfind
    (
        lattice + '-' + precision
    );

    if (!cstrIter.found())
    {
        OStringStream os;
        const bool badLattice = !lattices().found(lattice);
        os  << "Unknown " << (badLattice ? "lattice " : "precision ")
            << (badLattice ? lattice : precision) << nl
            << "    Valid lattices: " << lattices() << nl
            << "    Valid precisions: " << precisions();
        inputChecks::fatal
        (
            dict, badLattice ? "lattice" : "precision", os.str()
        );
    }

    return cstrIter()(domain, wallU, rates, force);
}


// ************************************************************************* //
