/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "ParticleImprint.H"
#include <cmath>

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


void Foam::coupling::particleImprint::shiftTorques
(
    const vectorField& force,
    vectorField& torque
) const
{
    if (!cover_.kept())
    {
        return;
    }
    forAll(torque, p)
    {
        torque[p] += shift_[p] ^ force[p];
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
    solidVolume_(0),
    shift_()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::coupling::particleImprint::imprint
(
    const vectorField& x,
    const scalarField& R,
    const vectorField& v,
    const vectorField& omega,
    const bool byPlanes
)
{
    cover_.assign(x, R, v, omega);
    shift_.clear();
    imprintCover(byPlanes);
}


void Foam::coupling::particleImprint::remakeCover
(
    const vectorField& x,
    const scalarField& R
)
{
    const vectorField zero(x.size(), Zero);
    cover_.assign(x, R, zero, zero);
    shift_.clear();
    #pragma omp parallel for schedule(dynamic)
    for (int kk = 0; kk < cover_.nPlanes(); ++kk)
    {
        cover_.coverPlane
        (
            kk,
            [](const sphereCover::planePart&, const sphereCover::rowSpan&, const scalar*) {}
        );
    }
}


void Foam::coupling::particleImprint::imprintKept
(
    const vectorField& x,
    const vectorField& v,
    const vectorField& omega,
    const bool byPlanes
)
{
    const vectorField& xc = cover_.x();
    if (x.size() != xc.size())
    {
        FatalErrorInFunction
            << x.size() << " spheres on the cover of " << xc.size()
            << abort(FatalError);
    }
    // The cover's centre less the present one, the nearest image across
    // the wrapped directions; the solid velocity of a cell at r from the
    // cover's centre is v + omega x (r + shift) about the present one
    const lbm::latticeGrid& g = cover_.grid();
    const scalar n[3] = {scalar(g.nx), scalar(g.ny), scalar(cover_.nzWhole())};
    shift_.setSize(x.size());
    vectorField vs(v);
    forAll(x, p)
    {
        vector d(xc[p] - x[p]);
        for (direction k = 0; k < 3; ++k)
        {
            if (cover_.periodic(k))
            {
                d[k] -= n[k]*std::round(d[k]/n[k]);
            }
        }
        shift_[p] = d;
        vs[p] += omega[p] ^ d;
    }
    cover_.keep(vs, omega);
    imprintCover(byPlanes);
}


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
