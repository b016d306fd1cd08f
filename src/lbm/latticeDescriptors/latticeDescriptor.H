/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Compile-time lattice descriptors (velocity sets) for the kernels.

    Directions are ordered rest first, then opposite pairs (2k-1, 2k),
    k = 1..nPairs, so that the kernels work on pair sums and differences
    and opp(2k-1) = 2k. Weights and velocities are constexpr: after loop
    unrolling the compiler folds every c_i component.

    D3Q15 (the paper's lattice): rest 2/9, 6 faces 1/9, 8 corners 1/72.
    D3Q19: rest 1/3, 6 faces 1/18, 12 edges 1/36.
    Both have c_s^2 = 1/3.

\*---------------------------------------------------------------------------*/

#ifndef latticeDescriptor_H
#define latticeDescriptor_H

namespace Foam
{
namespace lbm
{

struct D3Q15
{
    static constexpr const char* name = "D3Q15";
    static constexpr int Q = 15;
    static constexpr int nPairs = 7;

    static constexpr int c[Q][3] =
    {
        { 0, 0, 0},
        { 1, 0, 0}, {-1, 0, 0},
        { 0, 1, 0}, { 0,-1, 0},
        { 0, 0, 1}, { 0, 0,-1},
        { 1, 1, 1}, {-1,-1,-1},
        { 1, 1,-1}, {-1,-1, 1},
        { 1,-1, 1}, {-1, 1,-1},
        { 1,-1,-1}, {-1, 1, 1}
    };

    static constexpr double w[Q] =
    {
        2.0/9.0,
        1.0/9.0, 1.0/9.0, 1.0/9.0, 1.0/9.0, 1.0/9.0, 1.0/9.0,
        1.0/72.0, 1.0/72.0, 1.0/72.0, 1.0/72.0,
        1.0/72.0, 1.0/72.0, 1.0/72.0, 1.0/72.0
    };
};


struct D3Q19
{
    static constexpr const char* name = "D3Q19";
    static constexpr int Q = 19;
    static constexpr int nPairs = 9;

    static constexpr int c[Q][3] =
    {
        { 0, 0, 0},
        { 1, 0, 0}, {-1, 0, 0},
        { 0, 1, 0}, { 0,-1, 0},
        { 0, 0, 1}, { 0, 0,-1},
        { 1, 1, 0}, {-1,-1, 0},
        { 1,-1, 0}, {-1, 1, 0},
        { 1, 0, 1}, {-1, 0,-1},
        { 1, 0,-1}, {-1, 0, 1},
        { 0, 1, 1}, { 0,-1,-1},
        { 0, 1,-1}, { 0,-1, 1}
    };

    static constexpr double w[Q] =
    {
        1.0/3.0,
        1.0/18.0, 1.0/18.0, 1.0/18.0, 1.0/18.0, 1.0/18.0, 1.0/18.0,
        1.0/36.0, 1.0/36.0, 1.0/36.0, 1.0/36.0, 1.0/36.0, 1.0/36.0,
        1.0/36.0, 1.0/36.0, 1.0/36.0, 1.0/36.0, 1.0/36.0, 1.0/36.0
    };
};


//- The opposite direction (rest maps to itself)
constexpr int opposite(const int i)
{
    return i == 0 ? 0 : (i % 2 ? i + 1 : i - 1);
}


//- c * v for a compile-time integer c in {-1, 0, 1}, without a multiply
//  (0*v cannot be folded for floating point, this can)
template<class Real>
inline Real cTimes(const int c, const Real v)
{
    return c == 0 ? Real(0) : (c > 0 ? v : -v);
}


} // End namespace lbm
} // End namespace Foam

#endif

// ************************************************************************* //
