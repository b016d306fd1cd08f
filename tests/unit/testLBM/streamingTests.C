/*---------------------------------------------------------------------------*\
  lbmDemFoam: exactness of periodic streaming in the AA pattern
\*---------------------------------------------------------------------------*/

#include "LbmSolver.H"
#include <gtest/gtest.h>
#include <random>

using namespace Foam;
using namespace Foam::lbm;

namespace
{

// With zero relaxation rates the collision is the identity, exactly, for
// dyadic values (sums, differences and halves are exact); then every
// population must arrive bitwise at x + c_i t, wrapped periodically.
template<class L, class Real>
void checkStreaming(const label nSteps)
{
    const labelVector n(5, 4, 3);
    latticeDomain domain(n, {true, true, true}, {});
    LbmSolver<L, Real> s(domain, {}, {0, 0}, Zero);
    s.initialise(1, Zero);

    const latticeGrid& g = s.grid();
    std::mt19937 gen(3);
    std::uniform_int_distribution<int> pick(-64, 64);

    std::vector<Real> f0(L::Q*n.x()*n.y()*n.z());
    auto cell = [&](int x, int y, int z)
    {
        return x + n.x()*(y + n.y()*z);
    };

    for (int i = 0; i < L::Q; ++i)
    for (int z = 0; z < n.z(); ++z)
    for (int y = 0; y < n.y(); ++y)
    for (int x = 0; x < n.x(); ++x)
    {
        const Real v = Real(pick(gen))/Real(1024);
        f0[i*n.x()*n.y()*n.z() + cell(x, y, z)] = v;
        s.data()[i*g.blockSize + g.index(x, y, z)] = v;
    }

    for (label k = 0; k < nSteps; ++k)
    {
        s.step();
    }
    ASSERT_EQ(nSteps % 2, 0) << "compare in the natural (even) state";

    label mismatches = 0;
    for (int i = 0; i < L::Q; ++i)
    for (int z = 0; z < n.z(); ++z)
    for (int y = 0; y < n.y(); ++y)
    for (int x = 0; x < n.x(); ++x)
    {
        const int xs = ((x - L::c[i][0]*nSteps) % n.x() + n.x()) % n.x();
        const int ys = ((y - L::c[i][1]*nSteps) % n.y() + n.y()) % n.y();
        const int zs = ((z - L::c[i][2]*nSteps) % n.z() + n.z()) % n.z();
        const Real expected = f0[i*n.x()*n.y()*n.z() + cell(xs, ys, zs)];
        const Real found = s.data()[i*g.blockSize + g.index(x, y, z)];
        mismatches += (expected != found);
    }
    EXPECT_EQ(mismatches, 0) << L::name << " after " << nSteps << " steps";
}

} // End anonymous namespace


TEST(Streaming, PeriodicExactD3Q15Double)
{
    checkStreaming<D3Q15, double>(2);
    checkStreaming<D3Q15, double>(12);
}

TEST(Streaming, PeriodicExactD3Q19Double)
{
    checkStreaming<D3Q19, double>(2);
    checkStreaming<D3Q19, double>(12);
}

TEST(Streaming, PeriodicExactSingle)
{
    checkStreaming<D3Q15, float>(6);
    checkStreaming<D3Q19, float>(6);
}

// ************************************************************************* //
