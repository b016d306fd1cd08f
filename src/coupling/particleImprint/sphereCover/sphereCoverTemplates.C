/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "sphereCover.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class RowFunc>
void Foam::coupling::sphereCover::fillRows
(
    const planePart& part,
    planeData& plane,
    const label nCells,
    RowFunc& rowFunc
) const
{
    plane.gamma.resize(part.gamma0 + nCells);
    scalar* __restrict__ gRow = plane.gamma.data() + part.gamma0;
    const scalar* __restrict__ cut = plane.cut.data();
    for (label q = part.row0; q < part.row1; ++q)
    {
        const rowSpan& row = plane.rows[q];
        scalar* __restrict__ gm = gRow;
        for (int i = row.i0; i < row.a; ++i)
        {
            *gm++ = *cut++;
        }
        for (int i = row.a; i <= row.b; ++i)
        {
            *gm++ = 1;
        }
        for (int i = row.b + 1; i <= row.i1; ++i)
        {
            *gm++ = *cut++;
        }
        rowFunc(part, row, gRow);
        gRow = gm;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class RowFunc>
void Foam::coupling::sphereCover::coverPlane(const int kk, RowFunc rowFunc)
{
    planeData& plane = planes_[kk];
    if (kept_)
    {
        // The stored rows and fractions, flagged as the cover flags them
        for (const planePart& part : plane.parts)
        {
            const scalar* gRow = plane.gamma.data() + part.gamma0;
            for (label q = part.row0; q < part.row1; ++q)
            {
                const rowSpan& row = plane.rows[q];
                plane.rowHit[row.jj] = 1;
                rowFunc(part, row, gRow);
                gRow += row.i1 - row.i0 + 1;
            }
        }
        return;
    }
    plane.rows.clear();
    plane.gamma.clear();
    for (planePart& part : plane.parts)
    {
        const label p = part.particle;
        label nCells = 0;
        const label nCut = listRows(x_[p], R_[p], part, plane, nCells);
        if (nCut < 0)
        {
            continue;       // the plane misses the sphere
        }
        cutFractions(R_[p], part, plane, nCut);
        fillRows(part, plane, nCells, rowFunc);
    }
}


// ************************************************************************* //
