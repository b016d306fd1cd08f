/*---------------------------------------------------------------------------*\
  lbmDemFoam: lattice weights, isotropy and equilibrium moments
\*---------------------------------------------------------------------------*/

#include "latticeDescriptor.H"
#include "LbmSolver.H"
#include <gtest/gtest.h>
#include <cmath>

using namespace Foam;
using namespace Foam::lbm;

namespace
{

template<class L>
void checkIsotropy()
{
    const double cs2 = 1.0/3.0;
    double w0 = 0;
    double m1[3] = {0, 0, 0};
    double m2[3][3] = {};
    double m3[3][3][3] = {};
    double m4[3][3][3][3] = {};

    for (int i = 0; i < L::Q; ++i)
    {
        w0 += L::w[i];
        for (int a = 0; a < 3; ++a)
        {
            m1[a] += L::w[i]*L::c[i][a];
            for (int b = 0; b < 3; ++b)
            {
                m2[a][b] += L::w[i]*L::c[i][a]*L::c[i][b];
                for (int c = 0; c < 3; ++c)
                {
                    m3[a][b][c] += L::w[i]*L::c[i][a]*L::c[i][b]*L::c[i][c];
                    for (int d = 0; d < 3; ++d)
                    {
                        m4[a][b][c][d] +=
                            L::w[i]*L::c[i][a]*L::c[i][b]*L::c[i][c]*L::c[i][d];
                    }
                }
            }
        }
    }

    EXPECT_NEAR(w0, 1, 1e-15);
    for (int a = 0; a < 3; ++a)
    {
        EXPECT_NEAR(m1[a], 0, 1e-15);
        for (int b = 0; b < 3; ++b)
        {
            EXPECT_NEAR(m2[a][b], (a == b)*cs2, 1e-15);
            for (int c = 0; c < 3; ++c)
            {
                EXPECT_NEAR(m3[a][b][c], 0, 1e-15);
                for (int d = 0; d < 3; ++d)
                {
                    const double iso =
                        cs2*cs2*((a == b)*(c == d) + (a == c)*(b == d)
                      + (a == d)*(b == c));
                    EXPECT_NEAR(m4[a][b][c][d], iso, 1e-15)
                        << L::name << " 4th moment " << a << b << c << d;
                }
            }
        }
    }
}


template<class L>
void checkPairs()
{
    EXPECT_EQ(L::Q, 2*L::nPairs + 1);
    for (int d = 0; d < 3; ++d)
    {
        EXPECT_EQ(L::c[0][d], 0);
    }
    for (int i = 1; i < L::Q; ++i)
    {
        const int o = opposite(i);
        EXPECT_EQ(opposite(o), i);
        EXPECT_DOUBLE_EQ(L::w[i], L::w[o]);
        for (int d = 0; d < 3; ++d)
        {
            EXPECT_EQ(L::c[i][d], -L::c[o][d]) << L::name << " pair " << i;
        }
    }
}


// Equilibrium of the solver: moments of feq(rho, u) through the lattice
template<class L>
void checkEquilibriumMoments()
{
    const double rho = 1.037;
    const double u[3] = {0.031, -0.017, 0.008};
    const double cs2 = 1.0/3.0;
    const double u2 = u[0]*u[0] + u[1]*u[1] + u[2]*u[2];

    double m0 = 0, m1[3] = {0, 0, 0}, m2[3][3] = {};
    for (int i = 0; i < L::Q; ++i)
    {
        const double cu = L::c[i][0]*u[0] + L::c[i][1]*u[1] + L::c[i][2]*u[2];
        const double feq = L::w[i]*rho*(1 + 3*cu + 4.5*cu*cu - 1.5*u2);
        m0 += feq;
        for (int a = 0; a < 3; ++a)
        {
            m1[a] += feq*L::c[i][a];
            for (int b = 0; b < 3; ++b)
            {
                m2[a][b] += feq*L::c[i][a]*L::c[i][b];
            }
        }
    }

    EXPECT_NEAR(m0, rho, 1e-15);
    for (int a = 0; a < 3; ++a)
    {
        EXPECT_NEAR(m1[a], rho*u[a], 1e-15);
        for (int b = 0; b < 3; ++b)
        {
            EXPECT_NEAR(m2[a][b], rho*(cs2*(a == b) + u[a]*u[b]), 1e-15)
                << L::name << " momentum flux " << a << b;
        }
    }
}


// initialise() then moments() returns the density and velocity set
template<class L, class Real>
void checkInitialiseRoundTrip(const double tol)
{
    latticeDomain domain(labelVector(4, 3, 5), {true, true, true}, {});
    const vector force(1e-5, -2e-5, 3e-6);
    LbmSolver<L, Real> solver(domain, {}, {1.25, 1.4}, force);

    const label n = domain.nCells();
    scalarField rho(n);
    vectorField u(n);
    forAll(rho, c)
    {
        rho[c] = 1 + 0.01*std::sin(0.7*c);
        u[c] = vector(0.02*std::cos(0.3*c), 0.01*std::sin(1.1*c), -0.005);
    }
    solver.initialise(rho, u);

    scalarField rho2;
    vectorField u2;
    solver.moments(rho2, u2);
    forAll(rho, c)
    {
        EXPECT_NEAR(rho2[c], rho[c], tol);
        for (direction d = 0; d < 3; ++d)
        {
            EXPECT_NEAR(u2[c][d], u[c][d], tol);
        }
    }
}

} // End anonymous namespace


TEST(Lattice, D3Q15Isotropy) { checkIsotropy<D3Q15>(); }
TEST(Lattice, D3Q19Isotropy) { checkIsotropy<D3Q19>(); }
TEST(Lattice, D3Q15OppositePairs) { checkPairs<D3Q15>(); }
TEST(Lattice, D3Q19OppositePairs) { checkPairs<D3Q19>(); }
TEST(Lattice, D3Q15PaperWeights)
{
    EXPECT_DOUBLE_EQ(D3Q15::w[0], 2.0/9.0);
    EXPECT_DOUBLE_EQ(D3Q15::w[1], 1.0/9.0);
    EXPECT_DOUBLE_EQ(D3Q15::w[7], 1.0/72.0);
}
TEST(Equilibrium, D3Q15Moments) { checkEquilibriumMoments<D3Q15>(); }
TEST(Equilibrium, D3Q19Moments) { checkEquilibriumMoments<D3Q19>(); }
TEST(Equilibrium, InitialiseRoundTripDouble)
{
    checkInitialiseRoundTrip<D3Q15, double>(1e-14);
    checkInitialiseRoundTrip<D3Q19, double>(1e-14);
}
TEST(Equilibrium, InitialiseRoundTripSingle)
{
    checkInitialiseRoundTrip<D3Q15, float>(2e-6);
    checkInitialiseRoundTrip<D3Q19, float>(2e-6);
}

// ************************************************************************* //
