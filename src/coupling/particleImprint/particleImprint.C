/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "ParticleImprint.H"

// * * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * //

void Foam::coupling::particleImprint::sumPlaneStatistics()
{
    // In plane order: the same whatever the number of threads
    nCovered_ = 0;
    solidVolume_ = 0;
    for (int kk = 0; kk < cover_.nPlanes(); ++kk)
    {
        nCovered_ += cover_.plane(kk).nCovered;
        solidVolume_ += cover_.plane(kk).volume;
    }
}


Foam::FixedList<bool, 3> Foam::coupling::particleImprint::wrapped
(
    const lbm::latticeDomain& domain
)
{
    // x or y split among processes does not wrap within a block: the
    // coupling hands the imprint each sphere's periodic images instead;
    // z wraps over the whole lattice's planes (sphereCover)
    FixedList<bool, 3> w(domain.periodic());
    for (direction d = 0; d < 2; ++d)
    {
        w[d] = w[d] && domain.decomposition().blocks()[d] == 1;
    }
    return w;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::coupling::particleImprint::particleImprint
(
    const lbm::lbmSolver& solver,
    const solidFractionModel& fraction,
    const weighting w,
    const scalar tau
)
:
    cover_
    (
        solver.grid(), wrapped(solver.domain()), fraction,
        solver.domain().offset().z(), solver.domain().n().z()
    ),
    fields_(solver.grid(), wrapped(solver.domain())[0], w, tau),
    byPlanes_(false),
    nCovered_(0),
    solidVolume_(0)
{}


// * * * * * * * * * * * * * * * * Selectors * * * * * * * * * * * * * * * * //

Foam::autoPtr<Foam::coupling::particleImprint>
Foam::coupling::particleImprint::New
(
    lbm::lbmSolver& solver,
    const solidFractionModel& fraction,
    const weighting w,
    const scalar tau
)
{
    if (solver.solidExchangeOf<float>())
    {
        return autoPtr<particleImprint>
        (
            new ParticleImprint<float>(solver, fraction, w, tau)
        );
    }
    return autoPtr<particleImprint>
    (
        new ParticleImprint<double>(solver, fraction, w, tau)
    );
}


// ************************************************************************* //
