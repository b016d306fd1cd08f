/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "edgeLengthSolidFraction.H"
#include "addToRunTimeSelectionTable.H"
#include <algorithm>
#include <cmath>

namespace Foam
{
namespace coupling
{
namespace solidFractionModels
{
    defineTypeNameAndDebug(edgeLength, 0);
    addToRunTimeSelectionTable(solidFractionModel, edgeLength, dictionary);
}
}
}


Foam::scalar Foam::coupling::solidFractionModels::edgeLength::partialFraction
(
    const vector& d,
    const scalar R
) const
{
    // Each edge runs along one axis a at fixed offsets (p, q) in the other
    // two: the part inside is |t| <= sqrt(R^2 - p^2 - q^2) around t = 0
    scalar inside = 0;
    for (direction a = 0; a < 3; ++a)
    {
        const direction b = (a + 1) % 3, c = (a + 2) % 3;
        const scalar t0 = d[a] - 0.5, t1 = d[a] + 0.5;
        for (const scalar sb : {-0.5, 0.5})
        {
            for (const scalar sc : {-0.5, 0.5})
            {
                const scalar h2 = R*R - sqr(d[b] + sb) - sqr(d[c] + sc);
                if (h2 > 0)
                {
                    const scalar h = std::sqrt(h2);
                    inside += std::max
                    (
                        std::min(t1, h) - std::max(t0, -h),
                        scalar(0)
                    );
                }
            }
        }
    }
    return inside/12;
}


// ************************************************************************* //
