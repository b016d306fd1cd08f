/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    Fused stream-collide kernel with in-place AA-pattern streaming on
    structure-of-arrays populations (one array per direction, ghost-padded).

    Even steps are local: read f_i(x) from slot i, collide, write f*_i to
    slot opp(i) of the same cell. Odd steps read f_i from slot opp(i) of
    x - c_i and write f*_i to slot i of x + c_i. With p_k = A_k + off(c_k)
    both reads and writes of an odd step go through the same 15 (19)
    pointers, so each cache line is read and written by the same thread:
    no second lattice, no write-allocate traffic. Boundaries are handled
    outside the kernel on the ghost layer (LbmSolver::boundaries, before
    and after each step), which keeps this loop free of branches.

    Populations are stored shifted by their weights (f_i - w_i rho0,
    rho0 = 1), which keeps single precision accurate at small Mach number.

    The collision is two-relaxation-time with Guo forcing:
        f*_i = f_i - w+ (f_i^s - e_i^s) - w- (f_i^a - e_i^a)
               + (1 - w+/2) S_i^s + (1 - w-/2) S_i^a
    worked on the sums S_k = f_{2k-1} + f_{2k} and differences D_k of
    opposite pairs; BGK is the case w- = w+.

    The kernel also returns mass, min/max density and max |u|^2 of the
    step for the watchdog (a NaN shows up in the mass).

    With Solid, cells partially covered by particles take the partially
    saturated cells collision of Noble & Torczynski (1998) with the
    superposition solid operator of Galindo-Torres (2013):
        f*_i = f_i - (1 - B) [TRT relaxation]_i + B Omega^s_i
        Omega^s_i = [f_opp(i) - f^eq_opp(i)(rho, u)] - [f_i - f^eq_i(rho, u_s)]
    where B is the cell's weighting of its solid fraction and u_s the local
    solid velocity (both set by the coupling per step). The momentum that
    Omega^s takes from the fluid, -sum_i B Omega^s_i c_i, is written as the
    cell's force on the solid. Cells with B = 0 are plain fluid cells, and
    rows flagged without solid take the plain collision (which costs less;
    their solid fields are not read, and their forces not written).

    streamCollideAA takes the solid fields of all cells from lattice-wide
    arrays; streamCollideAAPlanes sweeps the lattice plane by plane and
    takes each plane's fields from a solidPlaneSource just before it, and
    hands the plane's forces back just after, so that they stay in the
    sweeping thread's cache. Both run the same row body (collideRow).

\*---------------------------------------------------------------------------*/

#ifndef streamCollideAA_H
#define streamCollideAA_H

#include "latticeDescriptor.H"
#include "kernelTypes.H"
#include "solidPlaneSource.H"
#include "planeRanges.H"
#include <cstddef>
#include <omp.h>

namespace Foam
{
namespace lbm
{

//- c_i . a
template<class L, class Real>
inline Real cDot(const int i, const Real ax, const Real ay, const Real az)
{
    return
        cTimes(L::c[i][0], ax) + cTimes(L::c[i][1], ay)
      + cTimes(L::c[i][2], az);
}


//- Constants of the collision of one step
template<class Real>
struct collisionConstants
{
    Real omP, omM;      //!< relaxation rates
    Real cP, cM;        //!< (1 - omega)/2
    Real sP, sM;        //!< 1 - omega/2 (Guo source weights)
    Real Fx, Fy, Fz;    //!< force density

    template<bool Forced>
    static collisionConstants make(const relaxationRates<Real> r, const Real F[3])
    {
        return
        {
            r.omegaPlus, r.omegaMinus,
            Real(0.5)*(Real(1) - r.omegaPlus), Real(0.5)*(Real(1) - r.omegaMinus),
            Real(1) - Real(0.5)*r.omegaPlus, Real(1) - Real(0.5)*r.omegaMinus,
            Forced ? F[0] : Real(0), Forced ? F[1] : Real(0), Forced ? F[2] : Real(0)
        };
    }
};


//- Stream and collide the nx cells of one row through the direction
//  pointers p (row start, shifted for odd steps); Stats adds the row's
//  mass, min/max density and max |u|^2 to the arguments
template<class L, class Real, bool Odd, bool Forced, bool Stats, bool Solid>
inline __attribute__((always_inline)) void collideRow
(
    Real* const* pRow,
    const int nx,
    const collisionConstants<Real>& k0,
    const solidFields<Real>& sr,
    Real& rowMassSum,
    Real& rhoMinRow,
    Real& rhoMaxRow,
    Real& u2MaxRow
)
{
    constexpr int Q = L::Q;
    constexpr int nP = L::nPairs;

    Real* __restrict__ p[Q];
    for (int i = 0; i < Q; ++i)
    {
        p[i] = pRow[i];
    }

    const Real omP = k0.omP, omM = k0.omM;
    const Real cP = k0.cP, cM = k0.cM, sP = k0.sP, sM = k0.sM;
    const Real Fx = k0.Fx, Fy = k0.Fy, Fz = k0.Fz;

    const Real* __restrict__ sB = sr.B;
    const Real* __restrict__ sux = sr.u[0];
    const Real* __restrict__ suy = sr.u[1];
    const Real* __restrict__ suz = sr.u[2];
    Real* __restrict__ sFx = sr.force[0];
    Real* __restrict__ sFy = sr.force[1];
    Real* __restrict__ sFz = sr.force[2];

    Real rowMass = 0;
    Real rhoMin = rhoMinRow;
    Real rhoMax = rhoMaxRow;
    Real u2Max = u2MaxRow;

    #pragma omp simd reduction(+:rowMass) \
        reduction(min:rhoMin) reduction(max:rhoMax,u2Max)
    for (int x = 0; x < nx; ++x)
    {
        // Pair sums and differences of the incoming populations
        // (f_i read from slot opp(i) of x - c_i in odd steps)
        Real S[nP + 1], D[nP + 1];
        const Real f0 = p[0][x];

        #pragma GCC unroll 16
        for (int k = 1; k <= nP; ++k)
        {
            const Real a = Odd ? p[2*k][x] : p[2*k - 1][x];
            const Real b = Odd ? p[2*k - 1][x] : p[2*k][x];
            S[k] = a + b;
            D[k] = a - b;
        }

        Real rho = Real(1) + f0;
        Real jx = 0, jy = 0, jz = 0;

        #pragma GCC unroll 16
        for (int k = 1; k <= nP; ++k)
        {
            rho += S[k];
            jx += cTimes(L::c[2*k - 1][0], D[k]);
            jy += cTimes(L::c[2*k - 1][1], D[k]);
            jz += cTimes(L::c[2*k - 1][2], D[k]);
        }

        const Real invRho = Real(1)/rho;
        const Real ux = (Forced ? jx + Real(0.5)*Fx : jx)*invRho;
        const Real uy = (Forced ? jy + Real(0.5)*Fy : jy)*invRho;
        const Real uz = (Forced ? jz + Real(0.5)*Fz : jz)*invRho;
        const Real u2 = ux*ux + uy*uy + uz*uz;

        // rho (1 - 3/2 u^2) - 1: the shifted isotropic part
        const Real e0 = rho*(Real(1) - Real(1.5)*u2) - Real(1);
        const Real uF = Forced ? Real(3)*(ux*Fx + uy*Fy + uz*Fz) : 0;

        // Partially saturated cell: the fluid relaxes at (1 - B)
        // of its rates, the solid operator takes weight B
        const Real B = Solid ? sB[x] : Real(0);
        const Real vx = Solid ? sux[x] : Real(0);
        const Real vy = Solid ? suy[x] : Real(0);
        const Real vz = Solid ? suz[x] : Real(0);
        const Real e0s =
            Solid
          ? rho*(Real(1) - Real(1.5)*(vx*vx + vy*vy + vz*vz)) - Real(1)
          : Real(0);

        const Real oP = Solid ? (Real(1) - B)*omP : omP;
        const Real oM = Solid ? (Real(1) - B)*omM : omM;
        const Real hP = Solid ? Real(0.5)*(Real(1) - oP) : cP;
        const Real hM = Solid ? Real(0.5)*(Real(1) - oM) : cM;
        const Real gP = Solid ? Real(1) - Real(0.5)*oP : sP;
        const Real gM = Solid ? Real(1) - Real(0.5)*oM : sM;

        // The solid operator folded into the weights of the pair
        // sums and differences: hs = hP S + (oP - B) e^s + B e^s(u_s),
        // hd = (hM - B) D + (oM + B) e^a + B rho w c.u_s, that is
        // hs = hP S + w [E + rho/2 ((oP - B) cu^2 + B cv^2)] and
        // hd = (hM - B) D + w c.a with E = (oP - B) e0 + B e0(u_s),
        // a = 3 rho ((oM + B) u + B u_s), cu = 3 c.u, cv = 3 c.u_s
        const Real oPs = Solid ? oP - B : oP;
        const Real hMs = Solid ? hM - B : hM;
        const Real E = Solid ? oPs*e0 + B*e0s : Real(0);
        const Real halfRho = Real(0.5)*rho;
        const Real a3 = Real(3)*rho;
        const Real ax = Solid ? a3*((oM + B)*ux + B*vx) : Real(0);
        const Real ay = Solid ? a3*((oM + B)*uy + B*vy) : Real(0);
        const Real az = Solid ? a3*((oM + B)*uz + B*vz) : Real(0);

        // Per cell rather than per pair: 3 u, 3 u_s, rho/2 (oP - B), rho/2 B
        const Real u3x = Real(3)*ux, u3y = Real(3)*uy, u3z = Real(3)*uz;
        const Real v3x = Real(3)*vx, v3y = Real(3)*vy, v3z = Real(3)*vz;
        const Real qu = halfRho*oPs;
        const Real qv = halfRho*B;

        Real f0Out =
            Real(2)*hP*f0
          + (Solid ? E : oP*e0)*Real(L::w[0])
          - (Forced ? gP*Real(L::w[0])*uF : Real(0));
        p[0][x] = f0Out;

        #pragma GCC unroll 16
        for (int k = 1; k <= nP; ++k)
        {
            const int i = 2*k - 1;
            const Real w = Real(L::w[i]);
            const Real cu =
                Solid
              ? cDot<L>(i, u3x, u3y, u3z)
              : Real(3)*cDot<L>(i, ux, uy, uz);

            Real hs, hd;
            if (Solid)
            {
                const Real cv = cDot<L>(i, v3x, v3y, v3z);
                const Real ca = cDot<L>(i, ax, ay, az);
                hs = hP*S[k] + w*(E + qu*cu*cu + qv*cv*cv);
                hd = hMs*D[k] + w*ca;
            }
            else
            {
                const Real wr = w*rho;
                const Real es = w*e0 + Real(0.5)*wr*cu*cu;
                const Real ea = wr*cu;
                hs = hP*S[k] + oP*es;
                hd = hM*D[k] + oM*ea;
            }

            if (Forced)
            {
                const Real cF =
                    Real(3)*cDot<L>(i, Fx, Fy, Fz);
                hs += gP*w*(cu*cF - uF);
                hd += gM*w*cF;
            }

            // f*_i = hs + hd, f*_opp(i) = hs - hd
            if (Odd)
            {
                p[i][x] = hs + hd;
                p[i + 1][x] = hs - hd;
            }
            else
            {
                p[i + 1][x] = hs + hd;
                p[i][x] = hs - hd;
            }
        }

        if (Solid && B > Real(0))
        {
            // The fluid gains 2 B sum_k c_k m_k, m_k = e^a_k +
            // rho w_k c_k.u_s - D_k, the solid the opposite; by the
            // lattice's isotropy (sum_k w_k c_k c_k = I/6 over the
            // pairs) sum_k c_k m_k = (rho u_s - j)/2 + F/4
            const Real q = Forced ? Real(0.25) : Real(0);
            sFx[x] = Real(-2)*B*(Real(0.5)*(rho*vx - jx) + q*Fx);
            sFy[x] = Real(-2)*B*(Real(0.5)*(rho*vy - jy) + q*Fy);
            sFz[x] = Real(-2)*B*(Real(0.5)*(rho*vz - jz) + q*Fz);
        }

        if (Stats)
        {
            rowMass += rho;
            rhoMin = rho < rhoMin ? rho : rhoMin;
            rhoMax = rho > rhoMax ? rho : rhoMax;
            u2Max = u2 > u2Max ? u2 : u2Max;
        }
    }

    if (Stats)
    {
        rowMassSum += rowMass;
        rhoMinRow = rhoMin;
        rhoMaxRow = rhoMax;
        u2MaxRow = u2Max;
    }
}


//- Direction pointers of the row (y, z), shifted by c_i in odd steps
template<class L, bool Odd, class Real>
inline void rowPointers
(
    Real* A,
    const latticeGrid& g,
    const int y,
    const int z,
    Real** p
)
{
    const std::ptrdiff_t row = g.index(0, y, z);
    for (int i = 0; i < L::Q; ++i)
    {
        p[i] =
            A + i*g.blockSize + row
          + (Odd ? g.shift(L::c[i][0], L::c[i][1], L::c[i][2]) : 0);
    }
}


//- Store the watched quantities
inline void storeStats
(
    kernelStats& stats,
    const double mass,
    const double rhoMin,
    const double rhoMax,
    const double u2Max
)
{
    stats.mass = mass;
    stats.rhoMin = rhoMin;
    stats.rhoMax = rhoMax;
    stats.u2Max = u2Max;
}


//- The row (y, z): the partially saturated collision with the solid
//  fields sr of its first cell, or the plain one without (nullptr); its
//  mass is returned, the watched extremes updated
template<class L, class Real, bool Odd, bool Forced, bool Stats>
inline Real sweepRow
(
    Real* A,
    const latticeGrid& g,
    const int y,
    const int z,
    const collisionConstants<Real>& k0,
    const solidFields<Real>* sr,
    Real& rhoMin,
    Real& rhoMax,
    Real& u2Max
)
{
    Real* p[L::Q];
    rowPointers<L, Odd>(A, g, y, z, p);
    Real rowMass = 0;
    if (sr)
    {
        collideRow<L, Real, Odd, Forced, Stats, true>
        (
            p, g.nx, k0, *sr, rowMass, rhoMin, rhoMax, u2Max
        );
    }
    else
    {
        collideRow<L, Real, Odd, Forced, Stats, false>
        (
            p, g.nx, k0, solidFields<Real>{}, rowMass, rhoMin, rhoMax, u2Max
        );
    }
    return rowMass;
}


//- One stream-collide step of all interior cells.
//  Odd selects the odd (streaming) half of the AA pattern; Forced adds
//  the Guo force density F (lattice units); Stats measures the watched
//  quantities (a few percent of the step: the watchdog asks for them
//  every few steps only); Solid takes the solid fields of every cell
//  (padded index) from solid, in the rows (y + ny z) that solidRows flags
//  (all rows without it).
template<class L, class Real, bool Odd, bool Forced, bool Stats, bool Solid = false>
void streamCollideAA
(
    Real* __restrict__ A,
    const latticeGrid& g,
    const relaxationRates<Real> rates,
    const Real F[3],
    kernelStats& stats,
    const solidFields<Real>* solid = nullptr,
    const char* solidRows = nullptr
)
{
    const collisionConstants<Real> k0 =
        collisionConstants<Real>::template make<Forced>(rates, F);

    double mass = 0;
    Real rhoMin = Real(1e30);
    Real rhoMax = Real(-1e30);
    Real u2Max = 0;

    #pragma omp parallel for collapse(2) schedule(static) \
        reduction(+:mass) reduction(min:rhoMin) reduction(max:rhoMax,u2Max)
    for (int z = 0; z < g.nz; ++z)
    {
        for (int y = 0; y < g.ny; ++y)
        {
            const bool hasSolid =
                Solid
             && (!solidRows || solidRows[y + std::ptrdiff_t(g.ny)*z]);
            const solidFields<Real> sr =
                hasSolid ? solid->at(g.index(0, y, z)) : solidFields<Real>{};
            mass += double
            (
                sweepRow<L, Real, Odd, Forced, Stats>
                (
                    A, g, y, z, k0, hasSolid ? &sr : nullptr,
                    rhoMin, rhoMax, u2Max
                )
            );
        }
    }

    if (Stats)
    {
        storeStats(stats, mass, rhoMin, rhoMax, u2Max);
    }
}


//- The same step with the solid fields of each plane from a
//  solidPlaneSource: planes are swept whole by one thread each, in the
//  threads' contiguous ranges, the last ones taken over by whichever
//  thread is free (planeRanges). The source's work per plane varies with
//  the particles in it, and the host's cores with their load: chunks of 8
//  planes handed out in turn left one thread idle for about 0.4 ms of a
//  2.4 ms sweep at phi = 0.3; single planes, with the threads on
//  neighbouring planes, made the imprint slower. The mass is summed in
//  plane order (planeMass, nz values): the same whoever swept each plane
template<class L, class Real, bool Odd, bool Forced, bool Stats>
void streamCollideAAPlanes
(
    Real* __restrict__ A,
    const latticeGrid& g,
    const relaxationRates<Real> rates,
    const Real F[3],
    kernelStats& stats,
    solidPlaneSource<Real>& source,
    double* planeMass
)
{
    const collisionConstants<Real> k0 =
        collisionConstants<Real>::template make<Forced>(rates, F);
    const std::ptrdiff_t nxy = std::ptrdiff_t(g.nx)*g.ny;

    Real rhoMin = Real(1e30);
    Real rhoMax = Real(-1e30);
    Real u2Max = 0;

    const int nT = omp_get_max_threads();
    planeRanges planes(g.nz, nT);

    #pragma omp parallel num_threads(nT) \
        reduction(min:rhoMin) reduction(max:rhoMax,u2Max)
    {
        // (a team smaller than asked for leaves ranges to be taken over)
        const int t = omp_get_thread_num();
        for (int z = planes.next(t); z >= 0; z = planes.next(t))
        {
            const char* solidRows = nullptr;
            Real* b = source.beginPlane(z, solidRows);
            const solidFields<Real> plane
            {
                b, {b + nxy, b + 2*nxy, b + 3*nxy},
                {b + 4*nxy, b + 5*nxy, b + 6*nxy}
            };
            double mass = 0;
            for (int y = 0; y < g.ny; ++y)
            {
                const solidFields<Real> sr = plane.at(std::ptrdiff_t(y)*g.nx);
                mass += double
                (
                    sweepRow<L, Real, Odd, Forced, Stats>
                    (
                        A, g, y, z, k0, solidRows[y] ? &sr : nullptr,
                        rhoMin, rhoMax, u2Max
                    )
                );
            }
            source.endPlane(z);
            planeMass[z] = mass;
        }
    }

    if (Stats)
    {
        double mass = 0;
        for (int z = 0; z < g.nz; ++z)
        {
            mass += planeMass[z];
        }
        storeStats(stats, mass, rhoMin, rhoMax, u2Max);
    }
}


} // End namespace lbm
} // End namespace Foam

#endif

// ************************************************************************* //
