/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "planeCutSolidFraction.H"
#include "addToRunTimeSelectionTable.H"
#include <algorithm>
#include <cmath>

namespace Foam
{
namespace coupling
{
namespace solidFractionModels
{
    defineTypeNameAndDebug(planeCut, 0);
    addToRunTimeSelectionTable(solidFractionModel, planeCut, dictionary);
}
}
}


Foam::scalar Foam::coupling::solidFractionModels::planeCut::partialFraction
(
    const vector& d,
    const scalar R
) const
{
    if (magSqr(d) < sqr(SMALL))
    {
        return 1;
    }
    scalar gamma;
    planeCut::planeFractions(&d.x(), &d.y(), 1, d.z(), R, &gamma);
    return gamma;
}


void Foam::coupling::solidFractionModels::planeCut::planeFractions
(
    const scalar* __restrict__ x,
    const scalar* __restrict__ y,
    const label n,
    const scalar z,
    const scalar R,
    scalar* __restrict__ gamma
) const
{
    const scalar sagitta = 1/(12*R);
    const scalar z2 = z*z;
    const scalar cz = std::abs(z);
    const scalar eps = 1e-7;

    // The cube [0,1]^3 below the plane sum c_i x_i <= a, the normal scaled
    // to c1 + c2 + c3 = 1 (its L1 norm: one division for all of it), by
    // inclusion-exclusion over the corners; branch-free so that it
    // vectorises. Nearly axis-aligned normals: the small components are
    // floored (changes the volume by ~1e-7) to keep the corner sum well
    // conditioned
    #pragma omp simd
    for (label m = 0; m < n; ++m)
    {
        const scalar ax = std::abs(x[m]);
        const scalar cy = std::abs(y[m]);
        const scalar r = std::sqrt(x[m]*x[m] + y[m]*y[m] + z2);
        const scalar L1 = ax + cy + cz;
        const scalar a = (R - r - sagitta)*r/L1 + 0.5;

        const scalar inv = 1/L1;
        const scalar c1 = std::max(ax*inv, eps);
        const scalar c2 = std::max(cy*inv, eps);
        const scalar c3 = std::max(cz*inv, eps);
        auto cube = [](const scalar t) { const scalar u = std::max(t, scalar(0)); return u*u*u; };
        const scalar v =
            cube(a)
          - cube(a - c1) - cube(a - c2) - cube(a - c3)
          + cube(a - c1 - c2) + cube(a - c1 - c3) + cube(a - c2 - c3)
          - cube(a - c1 - c2 - c3);
        scalar g = std::min(std::max(v/(6*c1*c2*c3), scalar(0)), scalar(1));
        g = a <= 0 ? scalar(0) : g;
        g = a >= 1 ? scalar(1) : g;
        g = r < SMALL ? scalar(1) : g;
        gamma[m] = g;
    }
}


// ************************************************************************* //
