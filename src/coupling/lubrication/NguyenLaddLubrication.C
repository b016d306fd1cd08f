/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "NguyenLaddLubrication.H"
#include "inputChecks.H"
#include "mathematicalConstants.H"
#include "addToRunTimeSelectionTable.H"
#include <vector>
#include <cmath>
#include <algorithm>

namespace Foam
{
namespace coupling
{
namespace lubricationModels
{
    defineTypeNameAndDebug(NguyenLadd, 0);
    addToRunTimeSelectionTable(lubricationModel, NguyenLadd, dictionary);
}
}
}

using Foam::constant::mathematical::pi;


// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

// The distinct cells around cell ci (itself included), sorted. A periodic
// direction of fewer than 3 cells wraps the neighbourhood onto itself:
// each cell is listed once
void cellsAround
(
    const int ci[3],
    const int nc[3],
    const Foam::FixedList<bool, 3>& periodic,
    std::vector<Foam::label>& around
)
{
    around.clear();
    for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
    for (int dxc = -1; dxc <= 1; ++dxc)
    {
        int c[3] = {ci[0] + dxc, ci[1] + dy, ci[2] + dz};
        bool skip = false;
        for (Foam::direction d = 0; d < 3; ++d)
        {
            if (c[d] < 0 || c[d] >= nc[d])
            {
                if (!periodic[d]) { skip = true; }
                c[d] = (c[d] + nc[d]) % nc[d];
            }
        }
        if (!skip)
        {
            around.push_back(c[0] + nc[0]*(c[1] + nc[1]*c[2]));
        }
    }
    std::sort(around.begin(), around.end());
    around.erase(std::unique(around.begin(), around.end()), around.end());
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //


Foam::coupling::lubricationModels::NguyenLadd::NguyenLadd
(
    const dictionary& coeffs,
    const scalar mu,
    const scalar dx
)
:
    lubricationModel(mu, dx),
    hcNormal_
    (
        dx*inputChecks::getScalarOrDefault(coeffs, "normalCutoff", 0.67, 0, 10, true)
    ),
    hcTangential_
    (
        dx*inputChecks::getScalarOrDefault(coeffs, "tangentialCutoff", 0.5, 0, 10, true)
    ),
    hMin_
    (
        dx*inputChecks::getScalarOrDefault(coeffs, "minGap", 0.01, 0, 1, true)
    )
{
    if (hMin_ >= min(hcNormal_, hcTangential_))
    {
        inputChecks::fatal
        (
            coeffs, "minGap",
            "minGap must be below both cut-offs (normalCutoff,"
            " tangentialCutoff)"
        );
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::vector Foam::coupling::lubricationModels::NguyenLadd::pairForce
(
    const scalar a1,
    const scalar a2,
    const scalar gap,
    const vector& n,
    const vector& U12
) const
{
    const scalar h = max(gap, hMin_);
    const scalar Un = U12 & n;
    vector F(Zero);

    if (gap < hcNormal_)
    {
        const scalar ar = a1*a2/(a1 + a2);
        F -= 6*pi*mu_*ar*ar*(1/h - 1/hcNormal_)*Un*n;
    }
    if (gap < hcTangential_)
    {
        // Symmetrised in the roles of the spheres
        auto coeff = [](const scalar b)
        {
            return 8*b*(2 + b + 2*b*b)/(15*pow4(1 + b));
        };
        const scalar c = 0.5*(a1*coeff(a2/a1) + a2*coeff(a1/a2));
        const vector Ut = U12 - Un*n;
        F -= 6*pi*mu_*c*std::log(hcTangential_/h)*Ut;
    }
    return F;
}


Foam::vector Foam::coupling::lubricationModels::NguyenLadd::wallForce
(
    const scalar a,
    const scalar gap,
    const vector& n,
    const vector& U
) const
{
    const scalar h = max(gap, hMin_);
    const scalar Un = U & n;
    vector F(Zero);
    if (gap < hcNormal_)
    {
        F -= 6*pi*mu_*a*a*(1/h - 1/hcNormal_)*Un*n;
    }
    if (gap < hcTangential_)
    {
        F -= 6*pi*mu_*a*(8.0/15.0)*std::log(hcTangential_/h)*(U - Un*n);
    }
    return F;
}


void Foam::coupling::lubricationModels::NguyenLadd::addPairForces
(
    const vectorField& x,
    const scalarField& R,
    const vectorField& v,
    const vectorField& omega,
    const vector& L,
    const FixedList<bool, 3>& periodic,
    vectorField& F,
    vectorField& T,
    const label nOwned
) const
{
    const label n = x.size();
    const scalar hc = max(hcNormal_, hcTangential_);
    const scalar Rmax = max(R);

    // Linked cells of at least 2 Rmax + hc
    int nc[3];
    vector cs;
    for (direction d = 0; d < 3; ++d)
    {
        nc[d] = max(1, int(L[d]/(2*Rmax + hc)));
        cs[d] = L[d]/nc[d];
    }
    auto cellOf = [&](const vector& p, int c[3])
    {
        for (direction d = 0; d < 3; ++d)
        {
            c[d] = min(nc[d] - 1, max(0, int(p[d]/cs[d])));
        }
    };
    std::vector<label> head(nc[0]*nc[1]*nc[2], -1), next(n, -1);
    for (label i = 0; i < n; ++i)
    {
        int c[3];
        cellOf(x[i], c);
        const label k = c[0] + nc[0]*(c[1] + nc[1]*c[2]);
        next[i] = head[k];
        head[k] = i;
    }

    // Pairs i < j, each once; minimum image in periodic directions
    std::vector<label> around;
    for (label i = 0; i < n; ++i)
    {
        int ci[3];
        cellOf(x[i], ci);
        cellsAround(ci, nc, periodic, around);

        for (const label k : around)
        {
            for (label j = head[k]; j >= 0; j = next[j])
            {
                if (j <= i || (i >= nOwned && j >= nOwned))
                {
                    continue;
                }
                vector r = x[j] - x[i];
                for (direction d = 0; d < 3; ++d)
                {
                    if (periodic[d])
                    {
                        r[d] -= L[d]*std::round(r[d]/L[d]);
                    }
                }
                const scalar dist = mag(r);
                const scalar gap = dist - R[i] - R[j];
                if (gap >= hc || dist < SMALL)
                {
                    continue;
                }
                const vector e = r/dist;

                // Surface velocities at the gap
                const vector ui = v[i] + (omega[i] ^ (R[i]*e));
                const vector uj = v[j] + (omega[j] ^ (-R[j]*e));
                const vector Fi = pairForce(R[i], R[j], gap, e, ui - uj);

                F[i] += Fi;
                F[j] -= Fi;
                T[i] += (R[i]*e) ^ Fi;
                T[j] += (-R[j]*e) ^ (-Fi);
            }
        }
    }
}


void Foam::coupling::lubricationModels::NguyenLadd::addWallForces
(
    const vectorField& x,
    const scalarField& R,
    const vectorField& v,
    const vectorField& omega,
    const vector& L,
    const List<wall>& walls,
    vectorField& F,
    vectorField& T,
    List<vector>& wallF,
    const label nOwned
) const
{
    const label n = min(x.size(), nOwned);
    const scalar hc = max(hcNormal_, hcTangential_);

    forAll(walls, wi)
    {
        const label axis = walls[wi].face/2;
        const bool minFace = walls[wi].face % 2 == 0;
        vector nOut(Zero);
        nOut[axis] = minFace ? -1 : 1;
        const scalar wallPos = minFace ? 0 : L[axis];

        for (label i = 0; i < n; ++i)
        {
            const scalar gap = mag(x[i][axis] - wallPos) - R[i];
            if (gap >= hc)
            {
                continue;
            }
            const vector us = v[i] + (omega[i] ^ (R[i]*nOut));
            const vector Fi = wallForce(R[i], gap, nOut, us - walls[wi].U);
            F[i] += Fi;
            T[i] += (R[i]*nOut) ^ Fi;
            wallF[wi] -= Fi;
        }
    }
}


void Foam::coupling::lubricationModels::NguyenLadd::addForces
(
    const vectorField& x,
    const scalarField& R,
    const vectorField& v,
    const vectorField& omega,
    const vector& L,
    const FixedList<bool, 3>& periodic,
    const List<wall>& walls,
    vectorField& F,
    vectorField& T,
    List<vector>& wallF,
    const label nOwned
) const
{
    if (x.empty())
    {
        return;
    }
    addPairForces(x, R, v, omega, L, periodic, F, T, nOwned);
    addWallForces(x, R, v, omega, L, walls, F, T, wallF, nOwned);
}


void Foam::coupling::lubricationModels::NguyenLadd::print(Ostream& os) const
{
    os  << "    lubrication NguyenLadd: normal cut-off " << hcNormal_/dx_
        << ", tangential " << hcTangential_/dx_ << ", floor " << hMin_/dx_
        << " cells" << nl;
}


// ************************************************************************* //
