/*---------------------------------------------------------------------------*\
  lbmDemFoam: mass and momentum conservation of the collision operators
\*---------------------------------------------------------------------------*/

#include "LbmSolver.H"
#include "BGK.H"
#include "TRT.H"
#include <gtest/gtest.h>
#include <random>

using namespace Foam;
using namespace Foam::lbm;

namespace
{

// Total mass and physical momentum sum(rho u) of the lattice
void totals(const lbmSolver& s, scalar& mass, vector& momentum)
{
    scalarField rho;
    vectorField u;
    s.moments(rho, u);
    mass = sum(rho);
    momentum = Zero;
    forAll(rho, c)
    {
        momentum += rho[c]*u[c];
    }
}


// A periodic box far from equilibrium: random populations around a flow
template<class L, class Real>
void checkConservation
(
    const relaxationRates<scalar>& rates,
    const vector& force,
    const double tol
)
{
    latticeDomain domain(labelVector(6, 5, 7), {true, true, true}, {});
    LbmSolver<L, Real> s(domain, {}, rates, force);
    s.initialise(1, vector(0.03, -0.01, 0.02));

    std::mt19937 gen(17);
    std::uniform_real_distribution<double> noise(-1e-3, 1e-3);
    const latticeGrid& g = s.grid();
    for (int i = 0; i < L::Q; ++i)
    {
        for (int z = 0; z < g.nz; ++z)
        for (int y = 0; y < g.ny; ++y)
        for (int x = 0; x < g.nx; ++x)
        {
            s.data()[i*g.blockSize + g.index(x, y, z)] += Real(noise(gen));
        }
    }

    scalar m0, m1;
    vector p0, p1;
    totals(s, m0, p0);

    const label nSteps = 11;
    for (label k = 0; k < nSteps; ++k)
    {
        s.step();
    }
    totals(s, m1, p1);

    EXPECT_NEAR(m1/m0, 1, tol) << L::name << " mass";
    const vector expected = p0 + scalar(nSteps)*domain.nCells()*force;
    for (direction d = 0; d < 3; ++d)
    {
        EXPECT_NEAR(p1[d], expected[d], tol*m0)
            << L::name << " momentum component " << int(d);
    }
    EXPECT_NEAR(s.stats().mass/domain.nCells(), m1/domain.nCells(), tol);
}


relaxationRates<scalar> bgk(const scalar tau)
{
    return collisionModels::BGK(dictionary()).rates(tau);
}


relaxationRates<scalar> trt(const scalar tau, const scalar magic)
{
    dictionary d;
    d.add("magic", magic);
    return collisionModels::TRT(d).rates(tau);
}

} // End anonymous namespace


TEST(Collision, BGKRates)
{
    const auto r = bgk(0.8);
    EXPECT_DOUBLE_EQ(r.omegaPlus, 1/0.8);
    EXPECT_DOUBLE_EQ(r.omegaMinus, 1/0.8);
}

TEST(Collision, TRTMagicParameter)
{
    for (const scalar tau : {0.51, 0.8, 1.7})
    {
        for (const scalar magic : {3.0/16.0, 0.25})
        {
            const auto r = trt(tau, magic);
            const scalar tauMinus = 1/r.omegaMinus;
            EXPECT_NEAR((tau - 0.5)*(tauMinus - 0.5), magic, 1e-14);
            EXPECT_DOUBLE_EQ(r.omegaPlus, 1/tau);
        }
    }
}

TEST(Collision, TRTRejectsNonPositiveMagic)
{
    dictionary d;
    d.add("magic", -0.1);
    EXPECT_THROW(collisionModels::TRT{d}, Foam::IOerror);
}

TEST(Collision, UnknownModelIsRefused)
{
    dictionary d;
    d.add("collision", word("MRTX"));
    EXPECT_THROW(collisionModel::New(d), Foam::IOerror);
}

TEST(Collision, ConservationBGKDouble)
{
    checkConservation<D3Q15, double>(bgk(0.7), Zero, 1e-13);
    checkConservation<D3Q19, double>(bgk(1.3), Zero, 1e-13);
}

TEST(Collision, ConservationTRTDouble)
{
    checkConservation<D3Q15, double>(trt(0.6, 3.0/16.0), Zero, 1e-13);
    checkConservation<D3Q19, double>(trt(0.9, 0.25), Zero, 1e-13);
}

TEST(Collision, ConservationWithGuoForceDouble)
{
    const vector F(2e-5, -1e-5, 3e-5);
    checkConservation<D3Q15, double>(bgk(0.8), F, 1e-13);
    checkConservation<D3Q15, double>(trt(0.8, 3.0/16.0), F, 1e-13);
    checkConservation<D3Q19, double>(trt(1.1, 0.25), F, 1e-13);
}

TEST(Collision, ConservationSingle)
{
    // Round-off of float on ~200 cells: the drift stays at ~1e-7
    checkConservation<D3Q15, float>(trt(0.8, 3.0/16.0), Zero, 2e-6);
    checkConservation<D3Q19, float>(bgk(0.8), vector(1e-5, 0, 0), 2e-6);
}

// ************************************************************************* //
