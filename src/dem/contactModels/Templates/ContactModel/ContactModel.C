/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "ContactModel.H"

namespace Foam
{
namespace dem
{

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class Law>
ContactModel<Law>::ContactModel
(
    const dictionary& dict,
    const boxDomain& domain
)
:
    contactModel(dict, domain),
    law_(dict),
    pair_(law_.read(dict, nullptr)),
    wall_(domain.walls().size()),
    rolling_(pair_.muRoll > 0),
    wallNames_(domain.walls().size()),
    spills_(),
    threadWallForce_(),
    nPair_(),
    nWall_(),
    maxOv_()
{
    forAll(wall_, wi)
    {
        wall_[wi] = law_.read(dict, wallContactDict(dict, domain, wi));
        wallNames_[wi] = domain.walls()[wi].name;
        rolling_ = rolling_ || wall_[wi].muRoll > 0;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Law>
template<bool Clip, bool Roll>
inline void ContactModel<Law>::contact
(
    const params& p,
    const vector& n,
    const scalar delta,
    const scalar meff,
    const scalar reff,
    const vector& vr,
    const vector& wRel,
    const scalar dt,
    const bool update,
    vector& h,
    vector& F,
    vector& Tt,
    vector& M
) const
{
    const scalar vn = vr & n;
    const vector vt(vr - vn*n);

    scalar Fn, kt, gt;
    law_.normal(p, delta, meff, reff, vn, Fn, kt, gt);
    if (Clip)
    {
        Fn = std::max(Fn, scalar(0));
    }

    if (update)
    {
        // Rotate the history into the current tangent plane: project and
        // rescale to the old length, by 1/sqrt(1 - x), x = (h.n)^2/h^2.
        // The normal turns little in a step (x ~ (omega dt)^2), so a
        // series to x^2 is exact to round-off there (error 5/16 x^3); it
        // keeps a divide and a square root off the critical path.
        const scalar h2 = h & h;
        const scalar invH2 = 1/max(h2, VSMALL);
        const scalar hn = h & n;
        if (hn != 0)
        {
            const scalar x = hn*hn*invH2;
            h -= hn*n;
            if (x < 1e-5)
            {
                h *= 1 + x*(0.5 + 0.375*x);
            }
            else
            {
                // (a history along the normal, e.g. round-off in a head-on
                // contact, has no tangential part left)
                const scalar h2new = h & h;
                if (h2new > 0)
                {
                    h *= std::sqrt(h2/h2new);
                }
            }
        }
        h += dt*vt;
    }

    vector Ft(-kt*h - gt*vt);
    const scalar Ft2 = Ft & Ft;
    const scalar Fc = p.mu*std::abs(Fn);

    if (Ft2 > Fc*Fc)
    {
        // Sliding: Coulomb cap, history reset to the capped spring
        Ft *= Fc/std::sqrt(Ft2);
        if (update && kt > 0)
        {
            h = -(Ft + gt*vt)/kt;
        }
    }

    F = Fn*n + Ft;
    Tt = Ft ^ n;        // = -n x F_t; torque on i is r_i Tt

    if (Roll)
    {
        const vector w(wRel - (wRel & n)*n);
        const scalar wMag = std::sqrt(w & w);
        M = (wMag > 0 ? (-p.muRoll*reff*std::abs(Fn)/wMag)*w : vector(Zero));
    }
}


template<class Law>
template<bool Clip, bool Roll>
inline __attribute__((always_inline))
void ContactModel<Law>::pairContacts
(
    threadPass& tp,
    const particleI& p,
    vector& fi,
    vector& ti
) const
{
    const vector* __restrict__ x = tp.x;
    const vector* __restrict__ v = tp.v;
    const vector* __restrict__ w = tp.w;
    const scalar* __restrict__ r = tp.r;
    const scalar* __restrict__ m = tp.m;
    vector* __restrict__ f = tp.f;
    vector* __restrict__ tq = tp.tq;
    const label* __restrict__ off = tp.off;
    const label* __restrict__ nbr = tp.nbr;
    vector* __restrict__ hist = tp.hist;
    const boxDomain::periodicImage image = tp.image;
    const scalar dt = tp.dt;
    const bool update = tp.update;

    const label i = p.i;
    const scalar ri = p.r;
    const scalar mi = p.m;
    const label nOwned = tp.nOwned;
    const bool ghostRow = i >= nOwned;

    for (label k = off[i]; k < off[i + 1]; ++k)
    {
        const label j = nbr[k];
        if (ghostRow && j >= nOwned)
        {
            continue;       // two ghosts: their own processes' pair
        }
        scalar dx = p.x.x() - x[j].x();
        scalar dy = p.x.y() - x[j].y();
        scalar dz = p.x.z() - x[j].z();
        image(dx, dy, dz);
        const scalar r2 = dx*dx + dy*dy + dz*dz;
        const scalar rj = r[j];
        const scalar rs = ri + rj;

        if (r2 >= rs*rs)
        {
            if (update)
            {
                vector& h = hist[k];
                if (h.x() != 0 || h.y() != 0 || h.z() != 0)
                {
                    h = Zero;
                }
            }
            continue;
        }

        // (coincident centres: any normal, no division by zero)
        const scalar dist = std::sqrt(r2);
        const scalar invDist = 1/max(dist, VSMALL);
        const vector n(dx*invDist, dy*invDist, dz*invDist);
        const scalar delta = rs - dist;
        const scalar mj = m[j];
        const vector wj = w[j];

        const vector vr(p.v - v[j] - ((ri*p.w + rj*wj) ^ n));

        vector F, Tt, M;
        contact<Clip, Roll>
        (
            pair_, n, delta, mi*mj/(mi + mj), ri*rj/rs, vr,
            p.w - wj, dt, update, hist[k], F, Tt, M
        );

        fi += F;
        vector Ti(ri*Tt);
        vector Tj(rj*Tt);
        if (Roll)
        {
            Ti += M;
            Tj -= M;
        }
        ti += Ti;

        if (j >= tp.i0 && j < tp.i1)
        {
            f[j] -= F;
            tq[j] += Tj;
        }
        else
        {
            // Kept for the thread that owns j, added in thread order
            int d = 0;
            while (j >= tp.ts[d + 1])
            {
                ++d;
            }
            tp.sp[d].push_back({j, -F, Tj});
        }

        // (a pair of an own particle and a ghost is computed on both
        // processes, bitwise the same with the roles swapped)
        tp.np +=
            j < nOwned
          ? (!ghostRow || tp.id[j] < tp.id[i])
          : (tp.id[i] < tp.id[j]);
        const scalar Dmin = 2*std::min(ri, rj);
        if (delta*tp.ovD > tp.ovDelta*Dmin)
        {
            tp.ovDelta = delta;
            tp.ovD = Dmin;
        }
    }
}


template<class Law>
template<bool Clip, bool Roll>
inline __attribute__((always_inline))
void ContactModel<Law>::wallContacts
(
    const contactData& s,
    threadPass& tp,
    const particleI& p,
    vector& fi,
    vector& ti
) const
{
    const scalar dt = tp.dt;
    const bool update = tp.update;
    const label nWalls = tp.nWalls;
    const scalar ri = p.r;

    for (label wk = 0; wk < nWalls; ++wk)
    {
        const label a = s.wallAxis[wk];
        const scalar sign = s.wallSign[wk];
        const scalar delta = ri - sign*(p.x[a] - s.wallPos[wk]);
        vector& h = s.wallHistory[wk][p.i];

        if (delta <= 0)
        {
            if (update && (h.x() != 0 || h.y() != 0 || h.z() != 0))
            {
                h = Zero;
            }
            continue;
        }

        vector n(Zero);
        n[a] = sign;
        const vector vr(p.v - s.wallU[wk] - ri*(p.w ^ n));

        vector F, Tt, M;
        contact<Clip, Roll>
        (
            wall_[wk], n, delta, p.m, ri, vr, p.w, dt, update,
            h, F, Tt, M
        );

        fi += F;
        ti += ri*Tt;
        if (Roll)
        {
            ti += M;
        }
        tp.wf[wk] -= F;

        ++tp.nw;
        if (delta*tp.ovD > tp.ovDelta*2*ri)
        {
            tp.ovDelta = delta;
            tp.ovD = 2*ri;
        }
    }
}


template<class Law>
template<bool Clip, bool Roll>
void ContactModel<Law>::kernel(contactData& s, const int t) const
{
    const labelList& ts = *s.threadStart;
    threadPass tp
    {
        s.x, s.v, s.omega, s.radius, s.mass, s.f, s.torque,
        s.offsets, s.nbr, s.history, s.image, s.dt, s.updateHistory,
        s.nWalls, ts, ts[t], ts[t + 1], s.nOwned, s.id, spills_[t],
        threadWallForce_[t],
        0, 0, 0, 1
    };
    for (auto& q : tp.sp)
    {
        q.clear();
    }
    tp.wf.assign(tp.nWalls, Zero);

    for (label i = tp.i0; i < tp.i1; ++i)
    {
        const particleI p{i, tp.x[i], tp.v[i], tp.w[i], tp.r[i], tp.m[i]};

        vector fi(Zero), ti(Zero);
        pairContacts<Clip, Roll>(tp, p, fi, ti);
        if (i < tp.nOwned)
        {
            wallContacts<Clip, Roll>(s, tp, p, fi, ti);
        }

        tp.f[i] += fi;
        tp.tq[i] += ti;
    }

    nPair_[t] = tp.np;
    nWall_[t] = tp.nw;
    maxOv_[t] = tp.ovDelta/tp.ovD;
}


template<class Law>
void ContactModel<Law>::prepare(const int nT, const label) const
{
    spills_.resize(nT);
    for (auto& q : spills_)
    {
        q.resize(nT);
    }
    threadWallForce_.resize(nT);
    nPair_.assign(nT, 0);
    nWall_.assign(nT, 0);
    maxOv_.assign(nT, 0);
}


template<class Law>
void ContactModel<Law>::threadForces(contactData& s, const int t) const
{
    if (clip_)
    {
        rolling_ ? kernel<true, true>(s, t) : kernel<true, false>(s, t);
    }
    else
    {
        rolling_ ? kernel<false, true>(s, t) : kernel<false, false>(s, t);
    }
}


template<class Law>
void ContactModel<Law>::applySpills(contactData& s, const int t) const
{
    vector* __restrict__ f = s.f;
    vector* __restrict__ tq = s.torque;
    const int nT = spills_.size();
    for (int src = 0; src < nT; ++src)
    {
        for (const spill& e : spills_[src][t])
        {
            f[e.j] += e.F;
            tq[e.j] += e.T;
        }
    }
}


template<class Law>
void ContactModel<Law>::mergeStatistics(contactData& s) const
{
    const int nT = nPair_.size();
    s.nPairContacts = 0;
    s.nWallContacts = 0;
    s.maxOverlapRatio = 0;
    for (label wk = 0; wk < s.nWalls; ++wk)
    {
        s.wallForce[wk] = Zero;
    }
    for (int t = 0; t < nT; ++t)
    {
        s.nPairContacts += nPair_[t];
        s.nWallContacts += nWall_[t];
        s.maxOverlapRatio = std::max(s.maxOverlapRatio, maxOv_[t]);
        for (label wk = 0; wk < s.nWalls; ++wk)
        {
            s.wallForce[wk] += threadWallForce_[t][wk];
        }
    }
}


template<class Law>
void ContactModel<Law>::print(Ostream& os) const
{
    os  << "    contact model " << Law::name() << ", normal force "
        << (clip_ ? "clipped at zero (F_n >= 0)" : "not clipped") << nl
        << "      particle-particle: ";
    law_.print(os, pair_);
    os  << nl;
    forAll(wall_, wi)
    {
        os  << "      wall " << wallNames_[wi] << ": ";
        law_.print(os, wall_[wi]);
        os  << nl;
    }
}


} // End namespace dem
} // End namespace Foam

// ************************************************************************* //
