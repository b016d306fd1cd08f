/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "imprintFields.H"
#include <algorithm>

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<bool Inverse, class Real, class RowStart>
void Foam::coupling::imprintFields::writePlane
(
    planeData& plane,
    double* sums,
    Real* s,
    const std::ptrdiff_t stride,
    double* GS,
    const RowStart& rowStart,
    char* used,
    const bool clear,
    label& nCovered,
    scalar& volume
) const
{
    const int nx = grid_.nx;
    const std::ptrdiff_t nxy = std::ptrdiff_t(nx)*grid_.ny;

    for (int jj = 0; jj < grid_.ny; ++jj)
    {
        const std::ptrdiff_t first = rowStart(jj);
        double* __restrict__ G = GS + first;
        Real* __restrict__ sB = s + first;
        Real* __restrict__ sx = s + stride + first;
        Real* __restrict__ sy = s + 2*stride + first;
        Real* __restrict__ sz = s + 3*stride + first;

        if (!plane.rowHit[jj])
        {
            if (clear && used[jj])
            {
                std::fill_n(G, nx, 0.0);
                std::fill_n(sB, nx, Real(0));
                std::fill_n(sx, nx, Real(0));
                std::fill_n(sy, nx, Real(0));
                std::fill_n(sz, nx, Real(0));
            }
            used[jj] = 0;
            continue;
        }
        plane.rowHit[jj] = 0;
        used[jj] = 1;

        double* __restrict__ S = sums + std::ptrdiff_t(jj)*nx;
        double* __restrict__ X = S + nxy;
        double* __restrict__ Y = S + 2*nxy;
        double* __restrict__ Z = S + 3*nxy;

        label n = 0;
        double vol = 0;
        #pragma omp simd reduction(+:n, vol)
        for (int i = 0; i < nx; ++i)
        {
            // Uncovered cells have zero sums and get zeros
            const double Gi = S[i];
            const bool covered = Gi > 0;
            const double inv = 1/(covered ? Gi : 1.0);
            const double Gc = Gi < 1 ? Gi : 1;
            G[i] = Inverse ? inv : Gi;
            sB[i] = Real(B(Gc));
            sx[i] = Real(X[i]*inv);
            sy[i] = Real(Y[i]*inv);
            sz[i] = Real(Z[i]*inv);
            n += covered ? 1 : 0;
            vol += Gi;
            S[i] = 0;
            X[i] = 0;
            Y[i] = 0;
            Z[i] = 0;
        }
        nCovered += n;
        volume += vol;
    }
}


template<bool Inverse, class Real, class RowStart>
void Foam::coupling::imprintFields::partForces
(
    const planePart& part,
    const planeData& plane,
    const Real* F,
    const std::ptrdiff_t bs,
    const double* GS,
    const Real* Bc,
    const RowStart& rowStart
)
{
    const int nx = grid_.nx;
    const bool px = periodicX_;

    const scalar dz = part.dz, cx = part.cx;
    const scalar* gRow = plane.gamma.data() + part.gamma0;
    const rowSpan* rows = plane.rows.data();
    vector fp(Zero), tp(Zero);
    scalar slaved = 0, slavedR2 = 0;

    // Per row the sums of the shares of the cell forces f and of rx f;
    // the torque (rx, dy, dz) x f follows with the row's dy and dz
    for (label r = part.row0; r < part.row1; ++r)
    {
        const rowSpan& row = rows[r];
        double sfx = 0, sfy = 0, sfz = 0, srfy = 0, srfz = 0;
        double sw = 0, swx2 = 0;
        forRuns
        (
            row.i0, row.i1, nx, px,
            [&](const int lo, const int ii, const int len)
            {
                const scalar* __restrict__ gam = gRow + (lo - row.i0);
                const std::ptrdiff_t idx = rowStart(row) + ii;
                const double* __restrict__ G = GS + idx;
                const Real* __restrict__ Fx = F + idx;
                const Real* __restrict__ Fy = F + bs + idx;
                const Real* __restrict__ Fz = F + 2*bs + idx;
                const Real* __restrict__ Bm = Bc + idx;
                const scalar rx0 = lo + 0.5 - cx;
                // (runs are short: a vector reduction costs more than it
                // saves)
                for (int m = 0; m < len; ++m)
                {
                    // gamma_p > 0 implies a positive sum; its inverse
                    // is the one writePlane takes (the same rounding)
                    const double Gm = G[m];
                    const double inv = Inverse ? Gm : 1/(Gm > 0 ? Gm : 1.0);
                    const double share = gam[m]*inv;
                    const double fx = share*Fx[m];
                    const double fy = share*Fy[m];
                    const double fz = share*Fz[m];
                    const double rx = rx0 + m;
                    sfx += fx;
                    sfy += fy;
                    sfz += fz;
                    srfy += rx*fy;
                    srfz += rx*fz;
                    const double w = share*double(Bm[m]);
                    sw += w;
                    swx2 += w*rx*rx;
                }
            }
        );
        gRow += row.i1 - row.i0 + 1;

        const scalar dy = row.dy;
        fp += vector(sfx, sfy, sfz);
        tp += vector(dy*sfz - dz*sfy, dz*sfx - srfz, srfy - dy*sfx);
        slaved += sw;
        slavedR2 += swx2 + sw*(dy*dy + dz*dz);
    }

    partForce_[part.slot] = fp;
    partTorque_[part.slot] = tp;
    partSlaved_[part.slot] = slaved;
    partSlavedR2_[part.slot] = slavedR2;
}


// ************************************************************************* //
