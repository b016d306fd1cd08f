/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "randomPacking.H"
#include "neighbourList.H"
#include "mathematicalConstants.H"
#include <random>
#include <chrono>
#include <cmath>

using Foam::constant::mathematical::pi;

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

// Uniform in [0, 1) from the 53 high bits: the same on every platform
// (std::uniform_real_distribution is not specified bit for bit)
inline double uniform01(std::mt19937_64& gen)
{
    return (gen() >> 11)*0x1.0p-53;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::dem::randomPacking::randomPacking
(
    const boxDomain& domain,
    const settings& s
)
:
    domain_(domain),
    s_(s)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::dem::randomPacking::meanVolume
(
    const scalar Dmax,
    const scalar alpha
)
{
    // <D^3> for D uniform in [a, b]: (b^4 - a^4)/(4 (b - a))
    const scalar a = alpha*Dmax;
    const scalar b = Dmax;
    const scalar D3 =
        (b > a ? (pow4(b) - pow4(a))/(4*(b - a)) : pow3(b));
    return pi/6*D3;
}


Foam::scalar Foam::dem::randomPacking::overlapForces
(
    const particleCloud& cloud,
    const neighbourList& list,
    vectorField& F
) const
{
    const label n = cloud.size();
    const vector& L = domain_.L();
    const boxDomain::periodicImage image = domain_.image();
    const vector* __restrict__ x = cloud.x.cdata();
    const scalar* __restrict__ r = cloud.radius.cdata();
    const label* __restrict__ off = list.offsets();
    const label* __restrict__ nbr = list.nbr();

    F = Zero;
    scalar maxOv = 0;

    for (label i = 0; i < n; ++i)
    {
        vector fi(Zero);
        for (label k = off[i]; k < off[i + 1]; ++k)
        {
            const label j = nbr[k];
            const vector d(image(x[i] - x[j]));
            const scalar rs = r[i] + r[j];
            const scalar d2 = magSqr(d);
            if (d2 >= rs*rs)
            {
                continue;
            }
            const scalar dist = std::sqrt(d2);
            // Coincident centres: push apart along x (deterministic)
            const vector nrm(dist > 0 ? d/dist : vector(1, 0, 0));
            const scalar delta = rs - dist;
            fi += delta*nrm;
            F[j] -= delta*nrm;
            maxOv = max(maxOv, delta/(2*min(r[i], r[j])));
        }

        for (const boxDomain::wall& w : domain_.walls())
        {
            const label a = w.axis();
            const scalar pos = (w.face % 2) ? L[a] : 0;
            const scalar delta = r[i] - w.inwardSign()*(x[i][a] - pos);
            if (delta > 0)
            {
                fi[a] += w.inwardSign()*delta;
                maxOv = max(maxOv, delta/(2*r[i]));
            }
        }
        F[i] += fi;
    }
    return maxOv;
}


Foam::label Foam::dem::randomPacking::minimise
(
    particleCloud& cloud,
    neighbourList& list,
    const scalar tol,
    const label maxIter,
    scalar& maxOv
) const
{
    // FIRE with unit stiffness and mass, lengths in units of Dmax
    const scalar dtMax = 0.2, fInc = 1.1, fDec = 0.5;
    const scalar alpha0 = 0.1, fAlpha = 0.99;
    const label nMin = 5;
    const scalar maxStep = 0.05*s_.Dmax;
    const scalar halfSkin2 = sqr(0.5*list.skin());

    const label n = cloud.size();
    vectorField& x = cloud.x;
    vectorField& v = cloud.v;
    vectorField F(n);

    // Time scale sqrt(m/k) = 1 in units where lengths are in Dmax
    scalar dt = 0.1;
    scalar alpha = alpha0;
    label nPos = 0;

    v = Zero;
    list.build(cloud, domain_);
    v = Zero;

    for (label it = 0; it < maxIter; ++it)
    {
        if (list.maxDisplacementSqr(cloud, domain_) > halfSkin2)
        {
            list.build(cloud, domain_);
            F.setSize(n);
        }

        // Forces are in length units; scale to Dmax units
        maxOv = overlapForces(cloud, list, F);
        if (maxOv < tol)
        {
            v = Zero;
            return it;
        }
        F /= s_.Dmax;

        const scalar P = sum(F & v);
        if (P > 0)
        {
            const scalar vMag = std::sqrt(sum(magSqr(v)));
            const scalar FMag = std::sqrt(sum(magSqr(F)));
            if (FMag > 0)
            {
                v = (1 - alpha)*v + (alpha*vMag/FMag)*F;
            }
            if (++nPos > nMin)
            {
                dt = min(dt*fInc, dtMax);
                alpha *= fAlpha;
            }
        }
        else
        {
            nPos = 0;
            dt *= fDec;
            alpha = alpha0;
            v = Zero;
        }

        // Semi-implicit Euler, velocities in Dmax per unit time
        v += dt*F;
        forAll(x, i)
        {
            vector dx(dt*s_.Dmax*v[i]);
            const scalar m = mag(dx);
            if (m > maxStep)
            {
                dx *= maxStep/m;
            }
            x[i] += dx;
            for (direction c = 0; c < 3; ++c)
            {
                if (domain_.periodic(c))
                {
                    const scalar Lc = domain_.L()[c];
                    x[i][c] -= Lc*std::floor(x[i][c]/Lc);
                    if (x[i][c] >= Lc)
                    {
                        x[i][c] = 0;
                    }
                }
            }
        }
    }

    maxOv = overlapForces(cloud, list, F);
    v = Zero;
    return maxIter;
}


Foam::dem::randomPacking::result
Foam::dem::randomPacking::generate(particleCloud& cloud) const
{
    const auto t0 = std::chrono::steady_clock::now();
    result res;

    std::mt19937_64 gen(s_.seed);
    const scalar V = domain_.volume();
    const scalar Dmin = s_.alpha*s_.Dmax;

    // Diameters: stop where the solid volume is closest to phi V
    DynamicList<scalar> D;
    scalar Vs = 0;
    while (true)
    {
        const scalar Di = Dmin + (s_.Dmax - Dmin)*uniform01(gen);
        const scalar Vi = pi/6*pow3(Di);
        if (mag(Vs + Vi - s_.phi*V) >= mag(Vs - s_.phi*V))
        {
            break;
        }
        D.append(Di);
        Vs += Vi;
    }

    const label n = D.size();
    res.nParticles = n;
    res.phi = Vs/V;

    cloud.setSize(n);
    cloud.id = identity(n);
    forAll(D, i)
    {
        cloud.radius[i] = 0.5*D[i];
    }

    // Centres at random (inside the walls for the full size)
    const vector& L = domain_.L();
    forAll(D, i)
    {
        for (direction c = 0; c < 3; ++c)
        {
            const scalar u = uniform01(gen);
            if (domain_.periodic(c))
            {
                cloud.x[i][c] = u*L[c];
            }
            else
            {
                const scalar r = cloud.radius[i];
                cloud.x[i][c] = r + u*max(L[c] - 2*r, 0);
            }
        }
    }

    // Grow from phi ~ 0.3 to full size
    const scalarField R(cloud.radius);
    const scalar phiStart = 0.3;
    const scalar s0 =
        (res.phi > phiStart ? std::cbrt(phiStart/res.phi) : 1);
    const label stages = (s0 < 1 ? max(s_.stages, 1) : 0);

    neighbourList list(0.3*s_.Dmax, 1);
    list.setSizes(n, domain_.walls().size());

    label iterLeft = s_.maxIterations;
    scalar maxOv = 0;

    for (label k = 0; k <= stages && iterLeft > 0; ++k)
    {
        const scalar sc = (stages ? s0 + (1 - s0)*k/stages : 1);

        // The cloud is reordered by the list; radii follow the ids
        forAll(cloud.radius, i)
        {
            cloud.radius[i] = sc*R[cloud.id[i]];
        }

        const bool last = (k == stages);
        const scalar tol = last ? s_.maxOverlap : 1e-2;
        const label used = minimise(cloud, list, tol, iterLeft, maxOv);
        res.iterations += used;
        iterLeft -= used;
        if (maxOv >= tol)
        {
            break;
        }
        res.converged = last;
    }

    res.converged = res.converged && maxOv < s_.maxOverlap;
    res.maxOverlap = maxOv;

    // Back to id order
    labelList order(n);
    forAll(cloud.id, i)
    {
        order[cloud.id[i]] = i;
    }
    cloud.reorder(order);
    cloud.v = Zero;

    res.seconds = std::chrono::duration<double>
    (
        std::chrono::steady_clock::now() - t0
    ).count();
    return res;
}


// ************************************************************************* //
