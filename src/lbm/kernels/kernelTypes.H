/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    The types that the kernel shares with the solver, the collision models
    and a particle coupling: the padded grid, the relaxation rates, the
    solid fields of partially saturated cells and the watched quantities
    of a step. Plain data, in lattice units; this header pulls in neither
    the kernel nor OpenMP.

\*---------------------------------------------------------------------------*/

#ifndef lbm_kernelTypes_H
#define lbm_kernelTypes_H

#include <cstddef>

namespace Foam
{
namespace lbm
{

//- Padded grid geometry shared by kernels and boundary passes
struct latticeGrid
{
    //- Interior cells
    int nx, ny, nz;

    //- Padded row length, rows per plane (ny + 2), planes (nz + 2)
    std::ptrdiff_t sx, sy, sz;

    //- Offset of x = 0 in a row (keeps rows aligned)
    std::ptrdiff_t xo;

    //- Values per direction block (padded cells, rounded up)
    std::ptrdiff_t blockSize;

    //- Index of (x, y, z); ghosts at -1 and n
    std::ptrdiff_t index(const int x, const int y, const int z) const
    {
        return xo + x + sx*((y + 1) + sy*std::ptrdiff_t(z + 1));
    }

    //- Index shift of a lattice velocity
    std::ptrdiff_t shift(const int cx, const int cy, const int cz) const
    {
        return cx + sx*(cy + sy*std::ptrdiff_t(cz));
    }

    //- Interior cell count
    double nCells() const
    {
        return double(nx)*ny*nz;
    }
};


//- The padded grid of nx x ny x nz interior cells of values of valueSize
//  bytes: every row starts on 64 bytes (one ghost before it), one ghost
//  row and plane on each side, each direction's block rounded up to 64
//  bytes. The layout of the populations, and of a state file's (the
//  utility decomposeState maps one onto another)
inline latticeGrid paddedGrid
(
    const int nx,
    const int ny,
    const int nz,
    const std::size_t valueSize
)
{
    const std::ptrdiff_t align = 64/std::ptrdiff_t(valueSize);
    latticeGrid g;
    g.nx = nx;
    g.ny = ny;
    g.nz = nz;
    g.xo = align;
    g.sx = ((align + nx + 1 + align - 1)/align)*align;
    g.sy = ny + 2;
    g.sz = nz + 2;
    g.blockSize = ((g.sx*g.sy*g.sz + align - 1)/align)*align;
    return g;
}


//- Relaxation rates of the two-relaxation-time collision
template<class Real>
struct relaxationRates
{
    Real omegaPlus;
    Real omegaMinus;
};


//- Per-cell solid coverage (partially saturated cells) from a cell on:
//  the lattice's origin (padded indices), a plane's or a row's first cell
template<class Real>
struct solidFields
{
    //- Weighting B of the solid fraction, 0 in fluid cells
    const Real* B;

    //- Solid velocity components
    const Real* u[3];

    //- Force of the fluid on the solid in each covered cell (output)
    Real* force[3];

    //- The same fields from the cell o further on
    solidFields at(const std::ptrdiff_t o) const
    {
        return
        {
            B + o,
            {u[0] + o, u[1] + o, u[2] + o},
            {force[0] + o, force[1] + o, force[2] + o}
        };
    }
};


//- Watched quantities of one step
struct kernelStats
{
    long step = -1;         //!< step they were measured at (-1: never)
    double mass = 0;
    double rhoMin = 0;
    double rhoMax = 0;
    double u2Max = 0;
};


} // End namespace lbm
} // End namespace Foam

#endif

// ************************************************************************* //
