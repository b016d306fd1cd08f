/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "exactSolidFraction.H"
#include "addToRunTimeSelectionTable.H"
#include <algorithm>
#include <cmath>

namespace Foam
{
namespace coupling
{
namespace solidFractionModels
{
    defineTypeNameAndDebug(exact, 0);
    addToRunTimeSelectionTable(solidFractionModel, exact, dictionary);
}
}
}


namespace
{

using Foam::scalar;

// Antiderivative of sqrt(r^2 - X^2)
inline scalar G(const scalar X, const scalar r)
{
    const scalar t = std::min(std::max(X/r, scalar(-1)), scalar(1));
    return 0.5*(X*std::sqrt(std::max(r*r - X*X, scalar(0))) + r*r*std::asin(t));
}

// Area of the disk (radius r, centre 0) inside {X <= x, Y <= y}
scalar cornerArea(const scalar x, const scalar y, const scalar r)
{
    const scalar xc = std::min(std::max(x, -r), r);
    if (y >= r)
    {
        return 2*(G(xc, r) - G(-r, r));
    }
    if (y <= -r)
    {
        return 0;
    }

    // |X| <= Xs: the chord at height y cuts the column; outside it does not
    const scalar Xs = std::sqrt(r*r - y*y);
    scalar area = 0;

    // X in [-r, -Xs]: 2 s (y > 0) or 0 (y < 0)
    const scalar a1 = std::min(xc, -Xs);
    if (y > 0 && a1 > -r)
    {
        area += 2*(G(a1, r) - G(-r, r));
    }

    // X in [-Xs, Xs]: y + s
    const scalar b0 = -Xs;
    const scalar b1 = std::min(xc, Xs);
    if (b1 > b0)
    {
        area += y*(b1 - b0) + G(b1, r) - G(b0, r);
    }

    // X in [Xs, r]
    if (y > 0 && xc > Xs)
    {
        area += 2*(G(xc, r) - G(Xs, r));
    }
    return area;
}

} // End anonymous namespace


Foam::scalar Foam::coupling::solidFractionModels::exact::diskRectangleArea
(
    const scalar r,
    const scalar x0, const scalar x1,
    const scalar y0, const scalar y1
)
{
    if (r <= 0)
    {
        return 0;
    }
    return
        cornerArea(x1, y1, r) - cornerArea(x0, y1, r)
      - cornerArea(x1, y0, r) + cornerArea(x0, y0, r);
}


Foam::scalar Foam::coupling::solidFractionModels::exact::partialFraction
(
    const vector& d,
    const scalar R
) const
{
    // Cell [d - 1/2, d + 1/2] relative to the sphere centre
    const scalar x0 = d.x() - 0.5, x1 = d.x() + 0.5;
    const scalar y0 = d.y() - 0.5, y1 = d.y() + 0.5;
    const scalar z0 = std::max(d.z() - 0.5, -R);
    const scalar z1 = std::min(d.z() + 0.5, R);
    if (z1 <= z0)
    {
        return 0;
    }

    // Heights where the disk radius sqrt(R^2 - z^2) equals the distance to
    // an edge line or a corner of the face: A(z) has kinks there
    scalar breaks[16];
    int nb = 0;
    breaks[nb++] = z0;
    breaks[nb++] = z1;
    const scalar dist2[8] =
    {
        x0*x0, x1*x1, y0*y0, y1*y1,
        x0*x0 + y0*y0, x0*x0 + y1*y1, x1*x1 + y0*y0, x1*x1 + y1*y1
    };
    for (const scalar q : dist2)
    {
        const scalar h2 = R*R - q;
        if (h2 > 0)
        {
            const scalar h = std::sqrt(h2);
            for (const scalar zb : {h, -h})
            {
                if (zb > z0 && zb < z1)
                {
                    breaks[nb++] = zb;
                }
            }
        }
    }
    std::sort(breaks, breaks + nb);

    // 8-point Gauss-Legendre on each smooth piece
    static const scalar xg[4] =
    {
        0.1834346424956498, 0.5255324099163290,
        0.7966664774136267, 0.9602898564975363
    };
    static const scalar wg[4] =
    {
        0.3626837833783620, 0.3137066458778873,
        0.2223810344533745, 0.1012285362903763
    };

    scalar volume = 0;
    for (int k = 0; k + 1 < nb; ++k)
    {
        const scalar a = breaks[k], b = breaks[k + 1];
        if (b - a < 1e-15)
        {
            continue;
        }
        const scalar m = 0.5*(a + b), h = 0.5*(b - a);
        for (int q = 0; q < 4; ++q)
        {
            for (const scalar s : {-1.0, 1.0})
            {
                const scalar z = m + s*h*xg[q];
                const scalar r = std::sqrt(std::max(R*R - z*z, scalar(0)));
                volume += h*wg[q]*diskRectangleArea(r, x0, x1, y0, y1);
            }
        }
    }
    return std::min(std::max(volume, scalar(0)), scalar(1));
}


// ************************************************************************* //
