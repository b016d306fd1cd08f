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


inline Foam::scalar Foam::coupling::solidFractionModels::planeCut::cubeBelow
(
    const vector& n,
    const scalar L1,
    const scalar a
)
{
    if (a <= 0)
    {
        return 0;
    }
    if (a >= 1)
    {
        return 1;
    }

    // Nearly axis-aligned normals: floor the small components (changes the
    // volume by ~1e-7) so that the corner sum below stays well conditioned
    const scalar eps = 1e-7;
    const scalar inv = 1/L1;
    const scalar c1 = std::max(std::abs(n.x())*inv, eps);
    const scalar c2 = std::max(std::abs(n.y())*inv, eps);
    const scalar c3 = std::max(std::abs(n.z())*inv, eps);

    // Inclusion-exclusion over the corners of the cube
    auto cube = [](const scalar x) { return x > 0 ? x*x*x : scalar(0); };
    const scalar v =
        cube(a)
      - cube(a - c1) - cube(a - c2) - cube(a - c3)
      + cube(a - c1 - c2) + cube(a - c1 - c3) + cube(a - c2 - c3)
      - cube(a - c1 - c2 - c3);

    return std::min(std::max(v/(6*c1*c2*c3), scalar(0)), scalar(1));
}


Foam::scalar Foam::coupling::solidFractionModels::planeCut::cubeBelowPlane
(
    const vector& n,
    const scalar s
)
{
    const scalar L1 = std::abs(n.x()) + std::abs(n.y()) + std::abs(n.z());
    return cubeBelow(n, L1, s/L1 + 0.5);
}


Foam::scalar Foam::coupling::solidFractionModels::planeCut::partialFraction
(
    const vector& d,
    const scalar R
) const
{
    const scalar r = mag(d);
    if (r < SMALL)
    {
        return 1;
    }
    // The plane's offset scaled by the L1 norm of d (not of the unit
    // normal): one division for all of it
    const scalar L1 = std::abs(d.x()) + std::abs(d.y()) + std::abs(d.z());
    return cubeBelow(d, L1, (R - r - 1/(12*R))*r/L1 + 0.5);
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

    // The same arithmetic as partialFraction and cubeBelow, with the
    // branches as selections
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
