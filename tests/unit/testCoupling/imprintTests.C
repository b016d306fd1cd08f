/*---------------------------------------------------------------------------*\
  lbmDemFoam: the partially saturated cells imprint of spheres
\*---------------------------------------------------------------------------*/

#include "ParticleImprint.H"
#include "LbmSolver.H"
#include "dictionary.H"
#include <gtest/gtest.h>
#include <omp.h>
#include <cmath>
#include <random>

using namespace Foam;
using namespace Foam::lbm;
using Foam::coupling::particleImprint;
using Foam::coupling::ParticleImprint;
using Foam::coupling::solidFractionModel;

namespace
{

const scalar pi = M_PI;

autoPtr<solidFractionModel> model(const word& name)
{
    dictionary d;
    d.add("solidFraction", name);
    return solidFractionModel::New(d);
}

// nP random spheres in a box of n cells: centres, radii in [2.5, 4] cells,
// velocities and angular velocities
void randomSpheres
(
    const label n,
    const label nP,
    const unsigned seed,
    vectorField& x,
    scalarField& R,
    vectorField& v,
    vectorField& w
)
{
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> pos(0, n), rad(2.5, 4), vel(-0.01, 0.01);
    x.setSize(nP);
    R.setSize(nP);
    v.setSize(nP);
    w.setSize(nP);
    for (label p = 0; p < nP; ++p)
    {
        x[p] = vector(pos(gen), pos(gen), pos(gen));
        R[p] = rad(gen);
        v[p] = vector(vel(gen), vel(gen), vel(gen));
        w[p] = 0.1*vector(vel(gen), vel(gen), vel(gen));
    }
}


// A periodic box with one imprint of the given spheres
struct imprintCase
{
    latticeDomain domain;
    LbmSolver<D3Q15, double> solver;
    autoPtr<solidFractionModel> fraction;
    ParticleImprint<double> imprint;

    imprintCase(const label n, const word& method, const scalar tau = 0.8)
    :
        domain(labelVector(n, n, n), {true, true, true}, {}),
        solver(domain, {}, {1/tau, 1/tau}, Zero),
        fraction(model(method)),
        imprint(solver, *fraction, particleImprint::weighting::NobleTorczynski, tau)
    {}

    double gammaSum() const
    {
        const latticeGrid& g = solver.grid();
        double sum = 0;
        for (int z = 0; z < g.nz; ++z)
        for (int y = 0; y < g.ny; ++y)
        for (int x = 0; x < g.nx; ++x)
        {
            sum += imprint.coveredFraction(x, y, z);
        }
        return sum;
    }
};


vectorField field1(const vector& v) { return vectorField(1, v); }
scalarField field1(const scalar s) { return scalarField(1, s); }


// Two solvers with one imprint each, on the same periodic box (24 cells)
// and forcing, with nP random spheres, imprinted two ways and compared step
// after step
template<class Real>
struct imprintPair
{
    vectorField x, v, w;
    scalarField R;
    latticeDomain domain;
    autoPtr<solidFractionModel> fraction;
    LbmSolver<D3Q15, Real> sA, sB;
    ParticleImprint<Real> iA, iB;

    imprintPair(const label nP, const unsigned seed, const label n = 24, const scalar tau = 0.8)
    :
        x(), v(), w(), R(),
        domain(labelVector(n, n, n), {true, true, true}, {}),
        fraction(model("planeCut")),
        sA(domain, {}, {1/tau, 1/tau}, vector(1e-6, 0, 0)),
        sB(domain, {}, {1/tau, 1/tau}, vector(1e-6, 0, 0)),
        iA(sA, *fraction, particleImprint::weighting::NobleTorczynski, tau),
        iB(sB, *fraction, particleImprint::weighting::NobleTorczynski, tau)
    {
        randomSpheres(n, nP, seed, x, R, v, w);
    }

    //- Both take a step after their imprints; the forces, the torques,
    //  the covered cells and the fluid's moments must agree bit for bit.
    //  Returns A's forces
    vectorField stepAndCompare(const label step)
    {
        sA.step();
        sB.step();
        vectorField fA, tA, fB, tB;
        iA.forces(fA, tA);
        iB.forces(fB, tB);

        EXPECT_EQ(iA.nCovered(), iB.nCovered()) << "step " << step;
        EXPECT_EQ(iA.solidVolume(), iB.solidVolume()) << "step " << step;
        label fDiffer = 0, tDiffer = 0;
        forAll(fA, p)
        {
            fDiffer += fA[p] != fB[p];
            tDiffer += tA[p] != tB[p];
        }
        EXPECT_EQ(fDiffer, 0) << "spheres whose force differs, step " << step;
        EXPECT_EQ(tDiffer, 0) << "spheres whose torque differs, step " << step;

        scalarField rhoA, rhoB;
        vectorField uA, uB;
        sA.moments(rhoA, uA);
        sB.moments(rhoB, uB);
        label differ = 0;
        forAll(rhoA, c)
        {
            differ += (rhoA[c] != rhoB[c]) || (uA[c] != uB[c]);
        }
        EXPECT_EQ(differ, 0) << "cells whose moments differ, step " << step;
        return fA;
    }
};

} // End anonymous namespace


// The covered volume of a sphere off the grid against 4/3 pi R^3, for each
// method; cells wholly inside are exactly 1, wholly outside exactly 0
// (centres off the grid, on a lattice node and on a cell centre)
TEST(imprint, sphereVolumeByMethod)
{
  for (const vector& c : {vector(11.37, 12.81, 10.23), vector(12, 12, 12), vector(12.5, 12.5, 12.5)})
  {
    const scalar R = 4.3;
    const scalar V = 4.0/3.0*pi*R*R*R;

    // Relative volume error each method must reach at this radius (largest
    // of the three centres measured: 1.1e-9, 7.4e-4, 2.5e-3, 2.6e-2)
    const std::vector<std::pair<word, scalar>> methods
    {
        {"exact", 1e-8}, {"planeCut", 1.5e-3}, {"subSampled", 5e-3},
        {"edgeLength", 4e-2}
    };

    for (const auto& m : methods)
    {
        imprintCase t(24, m.first);
        t.imprint.imprint(field1(c), field1(R), field1(vector::zero), field1(vector::zero));

        EXPECT_NEAR(t.gammaSum()/V, 1, m.second) << m.first << " centre " << c.x() << " " << c.y() << " " << c.z();
        EXPECT_NEAR(t.imprint.solidVolume()/V, 1, m.second) << m.first << " centre " << c.x() << " " << c.y() << " " << c.z();

        const latticeGrid& g = t.solver.grid();
        for (int z = 0; z < g.nz; ++z)
        for (int y = 0; y < g.ny; ++y)
        for (int x = 0; x < g.nx; ++x)
        {
            const vector d(x + 0.5 - c.x(), y + 0.5 - c.y(), z + 0.5 - c.z());
            scalar near2 = 0, far2 = 0;
            for (direction a = 0; a < 3; ++a)
            {
                const scalar e = std::abs(d[a]);
                near2 += e > 0.5 ? sqr(e - 0.5) : 0;
                far2 += sqr(e + 0.5);
            }
            const double G = t.imprint.coveredFraction(x, y, z);
            if (far2 <= R*R)
            {
                ASSERT_EQ(G, 1.0) << m.first << " inside cell " << x << ' ' << y << ' ' << z;
            }
            else if (near2 >= R*R)
            {
                ASSERT_EQ(G, 0.0) << m.first << " outside cell " << x << ' ' << y << ' ' << z;
            }
            else
            {
                ASSERT_GE(G, 0.0);
                ASSERT_LE(G, 1.0);
            }
        }
    }
  }
}


// Cell by cell, the cheap methods against the exact volume (largest
// differences measured: planeCut 0.012, subSampled 0.071, edgeLength 0.27)
TEST(imprint, cellFractionsAgainstExact)
{
    const scalar R = 3.97;
    for (const vector& c : {vector(8, 8, 8), vector(8.31, 7.62, 8.09)})
    {
        imprintCase ex(16, "exact");
        ex.imprint.imprint(field1(c), field1(R), field1(vector::zero), field1(vector::zero));
        for (const auto& m : {std::pair<word, scalar>("planeCut", 2e-2), {"subSampled", 0.1}, {"edgeLength", 0.3}})
        {
            imprintCase t(16, m.first);
            t.imprint.imprint(field1(c), field1(R), field1(vector::zero), field1(vector::zero));
            const latticeGrid& g = t.solver.grid();
            scalar maxDiff = 0;
            for (int z = 0; z < g.nz; ++z)
            for (int y = 0; y < g.ny; ++y)
            for (int x = 0; x < g.nx; ++x)
            {
                maxDiff = max(maxDiff, mag(t.imprint.coveredFraction(x, y, z) - ex.imprint.coveredFraction(x, y, z)));
            }
            EXPECT_LT(maxDiff, m.second) << m.first << " centre " << c.x() << " " << c.y() << " " << c.z();
        }
    }
}


// A sphere across the periodic corner covers what it covers inside the box
TEST(imprint, periodicImages)
{
    const scalar R = 3.7;
    // Centres a lattice translation apart, exactly (dyadic fractions)
    imprintCase inside(20, "planeCut"), corner(20, "planeCut");
    inside.imprint.imprint(field1(vector(10.25, 10.625, 10.75)), field1(R), field1(vector::zero), field1(vector::zero));
    corner.imprint.imprint(field1(vector(0.25, 19.625, 0.75)), field1(R), field1(vector::zero), field1(vector::zero));

    EXPECT_NEAR(corner.gammaSum(), inside.gammaSum(), 1e-10*inside.gammaSum());
    EXPECT_EQ(corner.imprint.nCovered(), inside.imprint.nCovered());
}


// Fully covered cells move with the rigid body: u_s = v + omega x r; B = 1
TEST(imprint, solidVelocity)
{
    const scalar R = 5;
    const vector c(12.4, 11.7, 12.1), v(0.01, -0.02, 0.005), w(0.003, -0.001, 0.002);
    imprintCase t(24, "planeCut");
    t.imprint.imprint(field1(c), field1(R), field1(v), field1(w));

    const latticeGrid& g = t.solver.grid();
    const std::ptrdiff_t bs = g.blockSize;
    const double* s = t.solver.solidFieldData();
    label nInside = 0;
    for (int z = 0; z < g.nz; ++z)
    for (int y = 0; y < g.ny; ++y)
    for (int x = 0; x < g.nx; ++x)
    {
        const std::ptrdiff_t idx = g.index(x, y, z);
        if (t.imprint.coveredFraction(x, y, z) != 1.0)
        {
            continue;
        }
        ++nInside;
        const vector r(x + 0.5 - c.x(), y + 0.5 - c.y(), z + 0.5 - c.z());
        const vector us = v + (w ^ r);
        ASSERT_EQ(s[idx], 1.0);
        for (direction d = 0; d < 3; ++d)
        {
            ASSERT_NEAR(s[(d + 1)*bs + idx], us[d], 1e-15);
        }
    }
    EXPECT_GT(nInside, 200);
}


// Two overlapping spheres share their common cells: the fractions add
// (B from the clipped sum), a uniform cell force splits between them in
// proportion to their fractions, and the shares of each cell sum to one
TEST(imprint, sharedCellsAndForces)
{
    vectorField x(2);
    x[0] = vector(9.2, 10.1, 10.4);
    x[1] = vector(15.9, 10.3, 10.6);
    scalarField R(2);
    R[0] = 3.6;
    R[1] = 3.2;
    const vectorField zero(2, Zero);

    imprintCase both(24, "exact"), a(24, "exact"), b(24, "exact");
    both.imprint.imprint(x, R, zero, zero);
    a.imprint.imprint(vectorField(1, x[0]), scalarField(1, R[0]), field1(vector::zero), field1(vector::zero));
    b.imprint.imprint(vectorField(1, x[1]), scalarField(1, R[1]), field1(vector::zero), field1(vector::zero));

    // They overlap (gap -0.1): some cells are shared
    EXPECT_LT(both.imprint.nCovered(), a.imprint.nCovered() + b.imprint.nCovered());
    EXPECT_NEAR(both.gammaSum(), a.gammaSum() + b.gammaSum(), 1e-10);

    // A uniform force in every cell
    const vector f(0.3, -0.2, 0.1);
    const latticeGrid& g = both.solver.grid();
    const std::ptrdiff_t bs = g.blockSize;
    double* F = both.solver.solidForceData();
    double covered = 0;
    for (int z = 0; z < g.nz; ++z)
    for (int y = 0; y < g.ny; ++y)
    for (int xi = 0; xi < g.nx; ++xi)
    {
        const std::ptrdiff_t idx = g.index(xi, y, z);
        for (direction d = 0; d < 3; ++d)
        {
            F[d*bs + idx] = f[d];
        }
        covered += both.imprint.coveredFraction(xi, y, z) > 0;
    }

    vectorField force, torque;
    both.imprint.forces(force, torque);
    ASSERT_EQ(force.size(), 2);

    // Every covered cell hands out its whole force
    const vector total = force[0] + force[1];
    for (direction d = 0; d < 3; ++d)
    {
        EXPECT_NEAR(total[d], covered*f[d], 1e-10*mag(f)*covered);
    }

    // Alone, a sphere gets the whole force of each of its cells, and the
    // torque of those forces about its centre
    vectorField fa, ta;
    double* Fa = a.solver.solidForceData();
    std::copy(F, F + 3*bs, Fa);
    a.imprint.forces(fa, ta);
    vector arm(Zero);
    for (int z = 0; z < g.nz; ++z)
    for (int y = 0; y < g.ny; ++y)
    for (int xi = 0; xi < g.nx; ++xi)
    {
        if (a.imprint.coveredFraction(xi, y, z) > 0)
        {
            arm += vector(xi + 0.5, y + 0.5, z + 0.5) - x[0];
        }
    }
    const scalar na = a.imprint.nCovered();
    EXPECT_NEAR(mag(fa[0] - na*f), 0, 1e-12*na*mag(f));
    EXPECT_NEAR(mag(ta[0] - (arm ^ f)), 0, 1e-12*na*R[0]*mag(f));

    // Shared cells: the pair gets less each than alone, not more in total
    EXPECT_LT(mag(force[0]), mag(fa[0]));
}


// The imprint and the forces do not depend on the number of threads
TEST(imprint, threadCountIndependent)
{
    const label n = 32;
    const label nP = 60;
    vectorField x, v, w;
    scalarField R;
    randomSpheres(n, nP, 5, x, R, v, w);

    const int nMax = omp_get_max_threads();
    std::vector<double> s1;
    vectorField f1, t1;
    for (const int nThreads : {1, std::max(nMax, 2)})
    {
        omp_set_num_threads(nThreads);
        imprintCase t(n, "planeCut");
        t.imprint.imprint(x, R, v, w);

        const latticeGrid& g = t.solver.grid();
        const std::ptrdiff_t bs = g.blockSize;
        double* F = t.solver.solidForceData();
        for (std::ptrdiff_t i = 0; i < 3*bs; ++i)
        {
            F[i] = std::sin(0.37*i);
        }
        vectorField f, tq;
        t.imprint.forces(f, tq);

        const double* s = t.solver.solidFieldData();
        if (s1.empty())
        {
            s1.assign(s, s + 4*bs);
            f1 = f;
            t1 = tq;
        }
        else
        {
            EXPECT_TRUE(std::equal(s1.begin(), s1.end(), s)) << "solid fields";
            for (label p = 0; p < nP; ++p)
            {
                for (direction d = 0; d < 3; ++d)
                {
                    ASSERT_EQ(f[p][d], f1[p][d]) << "force of sphere " << p;
                    ASSERT_EQ(tq[p][d], t1[p][d]) << "torque of sphere " << p;
                }
            }
        }
    }
    omp_set_num_threads(nMax);
}


// The imprint by planes during the kernel's sweep gives the populations,
// forces, torques and imprint of the imprint into the solid fields, bit for
// bit, step after step, in double and single precision
template<class Real>
void checkByPlanes()
{
    imprintPair<Real> t(30, 11);
    vectorField& x = t.x;
    const vectorField& v = t.v;

    for (label step = 0; step < 3; ++step)
    {
        t.iA.imprint(x, t.R, v, t.w);
        t.iB.imprint(x, t.R, v, t.w, true);
        const vectorField fA = t.stepAndCompare(step);
        EXPECT_GT(mag(fA[0]), 0) << "the spheres feel the fluid";

        // The fields asked for afterwards are the imprint's
        const latticeGrid& g = t.sA.grid();
        label gDiffer = 0;
        for (int z = 0; z < g.nz; ++z)
        for (int y = 0; y < g.ny; ++y)
        for (int xi = 0; xi < g.nx; ++xi)
        {
            gDiffer += t.iA.coveredFraction(xi, y, z) != t.iB.coveredFraction(xi, y, z);
        }
        EXPECT_EQ(gDiffer, 0) << "cells whose sum of fractions differs";

        // The spheres move on
        x += 0.3*v/mag(v[0]);
    }
}


TEST(Imprint, byPlanesDuringTheSweepIsTheImprint)
{
    checkByPlanes<double>();
    checkByPlanes<float>();
}


// The rows flagged with solid are those with covered cells, cleared when the
// sphere leaves them; the other rows take the plain collision: after one
// step the cells of the rows that stream only from such rows equal, bit for
// bit, those of a solver without particles, in both imprint modes
TEST(Imprint, rowsWithoutSolidTakeThePlainCollision)
{
    const label n = 24;
    const scalar tau = 0.8;
    latticeDomain domain(labelVector(n, n, n), {true, true, true}, {});
    const vector F(1e-6, 2e-7, 0);

    // A flow that is not at rest, the same for both solvers
    scalarField rho(n*n*n);
    vectorField u(n*n*n);
    forAll(rho, c)
    {
        const scalar x = c % n, y = (c/n) % n, z = c/(n*n);
        rho[c] = 1 + 0.01*std::sin(0.3*x + 0.2*z);
        u[c] = 0.02*vector(std::sin(0.4*y), std::cos(0.3*z), std::sin(0.2*x + 0.1*y));
    }

    for (const bool byPlanes : {false, true})
    {
        LbmSolver<D3Q15, double> plain(domain, {}, {1/tau, 1/tau}, F);
        LbmSolver<D3Q15, double> psc(domain, {}, {1/tau, 1/tau}, F);
        auto fraction = model("planeCut");
        ParticleImprint<double> imprint
        (
            psc, *fraction, particleImprint::weighting::NobleTorczynski, tau
        );
        const latticeGrid& g = psc.grid();
        const char* rows = psc.solidRows();

        for (const vector& c : {vector(12.3, 12.2, 12.4), vector(12.3, 4.2, 4.4)})
        {
            plain.initialise(rho, u);
            psc.initialise(rho, u);
            imprint.imprint(field1(c), field1(3.6), field1(vector(0.01, 0, 0)), field1(vector::zero), byPlanes);
            plain.step();
            psc.step();
            vectorField fp, tp;
            imprint.forces(fp, tp);
            ASSERT_GT(mag(fp[0]), 0);

            scalarField rhoP, rhoS;
            vectorField uP, uS;
            plain.moments(rhoP, uP);
            psc.moments(rhoS, uS);

            // Rows with covered cells
            std::vector<char> covered(g.ny*g.nz, 0);
            label nSolidRows = 0, wrongFlags = 0;
            for (int z = 0; z < g.nz; ++z)
            for (int y = 0; y < g.ny; ++y)
            {
                char& cov = covered[y + g.ny*z];
                for (int x = 0; x < g.nx; ++x)
                {
                    cov = cov || imprint.coveredFraction(x, y, z) > 0;
                }
                if (!byPlanes)
                {
                    wrongFlags += bool(rows[y + g.ny*z]) != bool(cov);
                }
                nSolidRows += cov;
            }

            // The rows whose cells stream only from rows without solid
            label nPlainRows = 0, differ = 0;
            for (int z = 0; z < g.nz; ++z)
            for (int y = 0; y < g.ny; ++y)
            {
                bool near = false;
                for (int dz = -1; dz <= 1; ++dz)
                for (int dy = -1; dy <= 1; ++dy)
                {
                    near = near
                     || covered[(y + dy + n) % n + g.ny*((z + dz + n) % n)];
                }
                if (near)
                {
                    continue;
                }
                ++nPlainRows;
                for (int x = 0; x < g.nx; ++x)
                {
                    const label cell = x + n*(y + n*z);
                    differ += rhoP[cell] != rhoS[cell] || uP[cell] != uS[cell];
                }
            }
            EXPECT_EQ(wrongFlags, 0) << "rows flagged wrongly, sphere at y " << c.y();
            EXPECT_EQ(differ, 0) << "cells of rows without solid that differ, sphere at y " << c.y() << (byPlanes ? " by planes" : "");
            EXPECT_GT(nSolidRows, 40);
            EXPECT_GT(nPlainRows, 400);
        }
    }
}


// A kept cover of spheres that have not moved is the imprint, bit for bit:
// the stored rows and fractions hand the same sums, with the velocities of
// each step, by planes during the sweep
TEST(Imprint, keptCoverOfSpheresAtRestIsTheImprint)
{
    imprintPair<double> t(30, 17);
    const vectorField& x = t.x;
    const scalarField& R = t.R;
    vectorField& v = t.v;
    vectorField& w = t.w;

    for (label step = 0; step < 4; ++step)
    {
        t.iA.imprint(x, R, v, w, true);
        if (step == 0)
        {
            t.iB.imprint(x, R, v, w, true);
        }
        else
        {
            t.iB.imprintKept(x, v, w, true);
        }
        EXPECT_EQ(t.iB.kept(), step > 0);
        t.stepAndCompare(step);

        // New velocities each step, the same spheres' places
        v *= -1.3;
        w *= 0.7;
    }
}


// A sphere that moved (here across the periodic wrap in x) keeps the cells
// of its cover; their solid velocity is its rigid motion about its present
// centre, and so is the torque summed back (the force is the cover's)
TEST(Imprint, keptCoverTakesThePresentCentre)
{
    const label n = 24;
    const scalar R = 4.2;
    const vector c0(0.4, 12.2, 12.1);
    const vector c1(n - 0.3, 12.4, 12.0);   // moved by (-0.7, 0.2, -0.1)
    const vector v(0.01, -0.02, 0.005), w(0.003, -0.001, 0.002);

    imprintCase kept(n, "planeCut"), fresh(n, "planeCut");
    kept.imprint.imprint(field1(c0), field1(R), field1(vector::zero), field1(vector::zero));
    kept.imprint.imprintKept(field1(c1), field1(v), field1(w));
    fresh.imprint.imprint(field1(c0), field1(R), field1(v), field1(w));

    // r from the present centre, the nearest periodic image
    auto arm = [&](const int x, const int y, const int z)
    {
        vector r(vector(x + 0.5, y + 0.5, z + 0.5) - c1);
        for (direction d = 0; d < 3; ++d)
        {
            r[d] -= n*std::round(r[d]/n);
        }
        return r;
    };

    const latticeGrid& g = kept.solver.grid();
    const std::ptrdiff_t bs = g.blockSize;
    const double* s = kept.solver.solidFieldData();
    double* F = kept.solver.solidForceData();
    double* Ff = fresh.solver.solidForceData();
    label nInside = 0, nCells = 0;
    vector fSum(Zero), tSum(Zero);
    for (int z = 0; z < g.nz; ++z)
    for (int y = 0; y < g.ny; ++y)
    for (int x = 0; x < g.nx; ++x)
    {
        const std::ptrdiff_t idx = g.index(x, y, z);
        const vector f(std::sin(0.3*x + 0.1*z), std::cos(0.2*y), std::sin(0.5*z - 0.2*x));
        for (direction d = 0; d < 3; ++d)
        {
            F[d*bs + idx] = f[d];
            Ff[d*bs + idx] = f[d];
        }
        const scalar gamma = kept.imprint.coveredFraction(x, y, z);
        ASSERT_EQ(gamma, fresh.imprint.coveredFraction(x, y, z)) << "the cover's cells";
        if (gamma <= 0)
        {
            continue;
        }
        ++nCells;
        fSum += f;
        tSum += arm(x, y, z) ^ f;
        if (gamma == 1.0)
        {
            ++nInside;
            const vector us = v + (w ^ arm(x, y, z));
            for (direction d = 0; d < 3; ++d)
            {
                ASSERT_NEAR(s[(d + 1)*bs + idx], us[d], 1e-15)
                    << "solid velocity at (" << x << " " << y << " " << z << ")";
            }
        }
    }
    EXPECT_GT(nInside, 150);

    vectorField fk, tk, ff, tf;
    kept.imprint.forces(fk, tk);
    fresh.imprint.forces(ff, tf);
    EXPECT_EQ(fk[0], ff[0]) << "the force is the cover's";
    EXPECT_LT(mag(fk[0] - fSum), 1e-12*nCells);
    EXPECT_LT(mag(tk[0] - tSum), 1e-12*nCells*R) << "torque about the present centre";
    EXPECT_GT(mag(tk[0] - tf[0]), 1e-3*mag(tSum)) << "and not about the cover's";
}


// ************************************************************************* //
