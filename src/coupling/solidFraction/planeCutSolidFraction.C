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


Foam::scalar Foam::coupling::solidFractionModels::planeCut::cubeBelowPlane
(
    const vector& n,
    const scalar s
)
{
    // Reflect to positive normals on the unit cube [0,1]^3 and scale so
    // that c1 + c2 + c3 = 1: sum c_i x_i <= a
    scalar c1 = std::abs(n.x()), c2 = std::abs(n.y()), c3 = std::abs(n.z());
    const scalar sum = c1 + c2 + c3;
    const scalar a = s/sum + 0.5;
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
    c1 = std::max(c1/sum, eps);
    c2 = std::max(c2/sum, eps);
    c3 = std::max(c3/sum, eps);

    // Inclusion-exclusion over the corners of the cube
    auto cube = [](const scalar x) { return x > 0 ? x*x*x : scalar(0); };
    const scalar v =
        cube(a)
      - cube(a - c1) - cube(a - c2) - cube(a - c3)
      + cube(a - c1 - c2) + cube(a - c1 - c3) + cube(a - c2 - c3)
      - cube(a - c1 - c2 - c3);

    return std::min(std::max(v/(6*c1*c2*c3), scalar(0)), scalar(1));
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
    return cubeBelowPlane(d/r, R - r - 1/(12*R));
}


// ************************************************************************* //
