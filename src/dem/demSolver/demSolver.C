/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "demSolver.H"
#include "binaryState.H"
#include "inputChecks.H"
#include "OStringStream.H"
#include "mathematicalConstants.H"
#include <cmath>
#include <omp.h>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

// The per-particle arrays of the state file, in file order (one list for
// writing and reading)
template<class Cloud, class Action>
void forParticleBlocks(Cloud& c, Action act)
{
    act("id", c.id);
    act("radius", c.radius);
    act("position", c.x);
    act("velocity", c.v);
    act("omega", c.omega);
    act("force", c.f);
    act("torque", c.torque);
    act("externalForce", c.fExt);
    act("externalTorque", c.torqueExt);
}


// The half kick of one particle: v += dt/2 (F + F_ext)/m, omega += dt/2
// (T + T_ext)/I, the external part only where it may be non-zero. The
// same code in both half kicks of a step (the first one fused with the
// drift, particle by particle)
struct halfKick
{
    Foam::vector* __restrict__ v;
    Foam::vector* __restrict__ w;
    const Foam::vector* __restrict__ f;
    const Foam::vector* __restrict__ tq;
    const Foam::scalar* __restrict__ invM;
    const Foam::scalar* __restrict__ invI;
    const Foam::vector* __restrict__ fExt;
    const Foam::vector* __restrict__ tExt;
    const Foam::scalar hdt;
    const bool external;

    halfKick
    (
        Foam::dem::particleCloud& c,
        const Foam::scalar hdt,
        const bool external
    )
    :
        v(c.v.data()),
        w(c.omega.data()),
        f(c.f.cdata()),
        tq(c.torque.cdata()),
        invM(c.invMassKick.cdata()),
        invI(c.invInertiaKick.cdata()),
        fExt(c.fExt.cdata()),
        tExt(c.torqueExt.cdata()),
        hdt(hdt),
        external(external)
    {}

    inline void operator()(const Foam::label i) const
    {
        if (external)
        {
            v[i] += (hdt*invM[i])*(f[i] + fExt[i]);
            w[i] += (hdt*invI[i])*(tq[i] + tExt[i]);
        }
        else
        {
            v[i] += (hdt*invM[i])*f[i];
            w[i] += (hdt*invI[i])*tq[i];
        }
    }
};

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::dem::demSolver::setTimeStep()
{
    const label n = cloud_.size();
    label iLight = 0, iHeavy = 0;
    forAll(cloud_.mass, i)
    {
        if (cloud_.mass[i] < cloud_.mass[iLight]) iLight = i;
        if (cloud_.mass[i] > cloud_.mass[iHeavy]) iHeavy = i;
    }

    tc_ = GREAT;
    stiffest_ = word::null;
    if (n > 0)
    {
        const label cand[2] = {iLight, iHeavy};
        for (const label a : cand)
        {
            for (const label b : cand)
            {
                const scalar t = model_->contactTime
                (
                    cloud_.mass[a], cloud_.radius[a],
                    cloud_.mass[b], cloud_.radius[b]
                );
                if (t < tc_)
                {
                    tc_ = t;
                    stiffest_ = "particle-particle";
                }
            }
            forAll(domain_->walls(), wi)
            {
                const scalar t = model_->wallContactTime
                (
                    wi, cloud_.mass[a], cloud_.radius[a]
                );
                if (t < tc_)
                {
                    tc_ = t;
                    stiffest_ = "particle-wall_" + domain_->walls()[wi].name;
                }
            }
        }
    }

    if (dict_.found("deltaT"))
    {
        OStringStream hint;
        hint<< "The DEM time step (s). The contact time of the stiffest"
            << " contact (" << stiffest_ << ") is t_c = " << tc_
            << " s: deltaT must be <= t_c/10 = " << tc_/10
            << " s; t_c/50 = " << tc_/50 << " s is the usual choice";
        dt_ = inputChecks::getScalar
        (
            dict_, "deltaT", 0, tc_/10, true, hint.str()
        );
    }
    else
    {
        const scalar steps = inputChecks::getScalarOrDefault
        (
            dict_, "stepsPerContact", 50, 10, GREAT, false,
            "Time steps per contact time t_c (dt = t_c/stepsPerContact)"
        );
        dt_ = tc_/steps;
    }
}


void Foam::dem::demSolver::makeList()
{
    scalar Dmax = 0;
    for (const scalar r : cloud_.radius)
    {
        Dmax = max(Dmax, 2*r);
    }
    list_.reset(new neighbourList(skinD_*Dmax, sortInterval_));
    list_->setSizes(cloud_.size(), domain_->walls().size());
}


void Foam::dem::demSolver::checkExternal()
{
    external_ = false;
    forAll(cloud_.fExt, i)
    {
        if (cloud_.fExt[i] != vector::zero || cloud_.torqueExt[i] != vector::zero)
        {
            external_ = true;
            return;
        }
    }
}


void Foam::dem::demSolver::setArrays
(
    contactData& s,
    List<vector*>& wallHist
)
{
    s.n = cloud_.size();
    s.x = cloud_.x.cdata();
    s.v = cloud_.v.cdata();
    s.omega = cloud_.omega.cdata();
    s.radius = cloud_.radius.cdata();
    s.mass = cloud_.mass.cdata();
    s.f = cloud_.f.data();
    s.torque = cloud_.torque.data();
    s.offsets = list_->offsets();
    s.nbr = list_->nbr();
    s.history = list_->history();
    s.threadStart = &list_->threadStart();
    forAll(wallHist, wi)
    {
        wallHist[wi] = list_->wallHistory(wi).data();
    }
    s.wallHistory = wallHist.cdata();
}


Foam::scalar Foam::dem::demSolver::kickDrift
(
    const label i0,
    const label i1,
    const scalar dt
)
{
    const vector L = domain_->L();
    const bool px = domain_->periodic(0);
    const bool py = domain_->periodic(1);
    const bool pz = domain_->periodic(2);
    vector* __restrict__ x = cloud_.x.data();
    const vector* __restrict__ x0 = list_->x0().cdata();
    const boxDomain::periodicImage image = domain_->image();
    const halfKick kickI(cloud_, 0.5*dt, external_);

    scalar dmax = 0;
    bool finite = true;
    for (label i = i0; i < i1; ++i)
    {
        kickI(i);

        vector xi(x[i] + dt*kickI.v[i]);
        finite = finite
         && std::isfinite(xi.x()) && std::isfinite(xi.y())
         && std::isfinite(xi.z());
        if (px)
        {
            if (xi.x() < 0) xi.x() += L.x();
            else if (xi.x() >= L.x()) xi.x() -= L.x();
        }
        if (py)
        {
            if (xi.y() < 0) xi.y() += L.y();
            else if (xi.y() >= L.y()) xi.y() -= L.y();
        }
        if (pz)
        {
            if (xi.z() < 0) xi.z() += L.z();
            else if (xi.z() >= L.z()) xi.z() -= L.z();
        }
        x[i] = xi;

        scalar ddx = xi.x() - x0[i].x();
        scalar ddy = xi.y() - x0[i].y();
        scalar ddz = xi.z() - x0[i].z();
        image(ddx, ddy, ddz);
        dmax = std::max(dmax, ddx*ddx + ddy*ddy + ddz*ddz);
    }
    // (a negative displacement marks a non-finite position: no list is
    // built from it, see listExpired)
    return finite ? dmax : -1;
}


bool Foam::dem::demSolver::listExpired(const std::vector<scalar>& d2)
{
    scalar dm = 0;
    for (const scalar d : d2)
    {
        nonFinite_ = nonFinite_ || d < 0;
        dm = std::max(dm, d);
    }
    return !nonFinite_ && dm > sqr(0.5*list_->skin());
}


void Foam::dem::demSolver::initForces
(
    const contactData& s,
    const label i0,
    const label i1
) const
{
    const vector g = gravity_;
    vector* __restrict__ f = s.f;
    vector* __restrict__ tq = s.torque;
    const scalar* __restrict__ m = s.mass;
    if (g != vector::zero)
    {
        for (label i = i0; i < i1; ++i)
        {
            f[i] = m[i]*g;
            tq[i] = Zero;
        }
    }
    else
    {
        for (label i = i0; i < i1; ++i)
        {
            f[i] = Zero;
            tq[i] = Zero;
        }
    }
}


void Foam::dem::demSolver::kick
(
    const label i0,
    const label i1,
    const scalar hdt
)
{
    const halfKick kickI(cloud_, hdt, external_);
    for (label i = i0; i < i1; ++i)
    {
        kickI(i);
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::dem::demSolver::demSolver
(
    const dictionary& dict,
    const boxDomain& box
)
:
    dict_(dict),
    rho_(inputChecks::getPositive(dict, "rho", "Particle density (kg/m^3)")),
    domain_(new boxDomain(box)),
    model_(contactModel::New(dict, *domain_)),
    gravity_(dict.getOrDefault<vector>("gravity", Zero)),
    cloud_(),
    list_(),
    skinD_
    (
        inputChecks::getScalarOrDefault
        (
            dict, "skin", 0.1, 0, 10, true,
            "Verlet skin in units of the largest diameter"
        )
    ),
    sortInterval_
    (
        inputChecks::getLabelOrDefault(dict, "sortInterval", 10, 0, labelMax)
    ),
    tc_(0),
    dt_(0),
    nSteps_(0),
    wallDisplacement_(domain_->walls().size(), Zero),
    wallAxis_(domain_->walls().size()),
    wallPos_(domain_->walls().size()),
    wallSign_(domain_->walls().size()),
    wallU_(domain_->walls().size()),
    wallForce_(domain_->walls().size(), Zero),
    external_(true),
    nPairContacts_(0),
    nWallContacts_(0),
    maxOverlap_(0),
    nonFinite_(false),
    extra_(nullptr),
    snapshot_()
{
    forAll(domain_->walls(), wi)
    {
        const boxDomain::wall& w = domain_->walls()[wi];
        wallAxis_[wi] = w.axis();
        wallPos_[wi] = domain_->wallPosition(wi);
        wallSign_[wi] = w.inwardSign();
        wallU_[wi] = w.U;
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::dem::demSolver::checkWalls(const dictionary& fileDict) const
{
    const vector& L = domain_->L();
    forAll(cloud_.x, i)
    {
        const vector& x = cloud_.x[i];
        const scalar r = cloud_.radius[i];
        for (const boxDomain::wall& w : domain_->walls())
        {
            const label a = w.axis();
            const scalar pos = (w.face % 2) ? L[a] : 0;
            const scalar gap = w.inwardSign()*(x[a] - pos);
            if (r - gap > 1e-3*2*r)
            {
                OStringStream os;
                os  << "Particle " << cloud_.id[i] << " at " << x
                    << " (diameter " << 2*r << " m) overlaps wall " << w.name
                    << " (" << boxDomain::faceNames[w.face] << ", "
                    << boxDomain::directionNames[a] << " = " << pos
                    << " m) by " << (r - gap)/(2*r) << " D at the start."
                    << nl << "    Allowed: at most 1e-3 D. Move the particle"
                    << " inside the box (its centre at least a radius from"
                    << " the wall), or regenerate with createParticles";
                inputChecks::fatal(fileDict, "position", os.str());
            }
        }
    }
}


void Foam::dem::demSolver::initialise()
{
    // Wrap periodic positions into the box
    for (vector& x : cloud_.x)
    {
        domain_->wrap(x);
    }

    cloud_.setMasses(rho_);
    checkExternal();
    makeList();
    list_->build(cloud_, *domain_);
    setTimeStep();

    // Forces of the initial state, no history increment
    step(0);
    nSteps_ = 0;
}


void Foam::dem::demSolver::step(const scalar dt)
{
    const label nWalls = wallAxis_.size();

    // The kernel's view of the arrays (refreshed after a rebuild, which
    // reorders the particles)
    List<vector*> wallHist(nWalls);
    contactData s;
    setArrays(s, wallHist);
    s.image = domain_->image();
    s.nWalls = nWalls;
    s.wallAxis = wallAxis_.cdata();
    s.wallPos = wallPos_.cdata();
    s.wallSign = wallSign_.cdata();
    s.wallU = wallU_.cdata();
    s.dt = dt;
    s.updateHistory = (dt > 0);
    s.wallForce = wallForce_.data();

    const int nT = s.threadStart->size() - 1;
    model_->prepare(nT, nWalls);
    std::vector<scalar> d2(nT, 0);
    bool rebuild = false;

    // One parallel region per step; each thread keeps to its particle
    // range of the neighbour list, so the result is deterministic. One
    // thread runs the same body without a region (its barriers and
    // singles are then trivial): opening even a one-thread region cost
    // about 6 us per step on a 2-core VM, a third of the step of 400
    // particles
    auto stepBody = [&]()
    {
        const int t = omp_get_thread_num();

        if (dt > 0)
        {
            d2[t] = kickDrift
            (
                (*s.threadStart)[t], (*s.threadStart)[t + 1], dt
            );

            #pragma omp barrier
            #pragma omp single
            {
                rebuild = listExpired(d2);
                forAll(wallDisplacement_, wi)
                {
                    wallDisplacement_[wi] += dt*wallU_[wi];
                }
            }

            if (nonFinite_)
            {
                return;     // the watchdog stops the run (nonFinite())
            }

            if (rebuild)
            {
                // All threads build (work-sharing inside build)
                list_->build(cloud_, *domain_);
                #pragma omp single
                {
                    setArrays(s, wallHist);
                }
            }
        }

        // Forces: gravity on the own range, then contacts (the external
        // forces are added in the kicks, see the class description)
        initForces(s, (*s.threadStart)[t], (*s.threadStart)[t + 1]);

        model_->threadForces(s, t);

        #pragma omp barrier

        model_->applySpills(s, t);

        // (with extra forces the second kick follows them, below)
        if (dt > 0 && !extra_)
        {
            kick((*s.threadStart)[t], (*s.threadStart)[t + 1], 0.5*dt);
        }
    };

    if (nT > 1)
    {
        #pragma omp parallel num_threads(nT)
        stepBody();
    }
    else
    {
        stepBody();
    }
    if (nonFinite_)
    {
        return;
    }

    model_->mergeStatistics(s);
    nPairContacts_ = s.nPairContacts;
    nWallContacts_ = s.nWallContacts;
    maxOverlap_ = s.maxOverlapRatio;

    if (extra_)
    {
        extra_->add(cloud_, cloud_.f, cloud_.torque);
        if (dt > 0)
        {
            kick(0, cloud_.size(), 0.5*dt);
        }
    }

    if (dt > 0)
    {
        ++nSteps_;
    }
}


void Foam::dem::demSolver::setAddedInertia
(
    const scalarField& mass,
    const scalarField& inertia
)
{
    forAll(mass, i)
    {
        cloud_.invMassKick[i] = 1/(cloud_.mass[i] + mass[i]);
        cloud_.invInertiaKick[i] = 1/(1/cloud_.invInertia[i] + inertia[i]);
    }
}


void Foam::dem::demSolver::snapshot()
{
    snapshot_.reset
    (
        new state
        {
            cloud_, *list_, nSteps_, wallDisplacement_, wallForce_,
            external_, nPairContacts_, nWallContacts_, maxOverlap_
        }
    );
}


void Foam::dem::demSolver::restoreSnapshot()
{
    if (!snapshot_)
    {
        return;
    }
    const state& s = *snapshot_;
    cloud_ = s.cloud;
    *list_ = s.list;
    nSteps_ = s.nSteps;
    wallDisplacement_ = s.wallDisplacement;
    wallForce_ = s.wallForce;
    external_ = s.external;
    nPairContacts_ = s.nPairContacts;
    nWallContacts_ = s.nWallContacts;
    maxOverlap_ = s.maxOverlap;
    nonFinite_ = false;
}


Foam::scalar Foam::dem::demSolver::maxSpeed() const
{
    scalar v2 = 0;
    for (const vector& v : cloud_.v)
    {
        const scalar m2 = magSqr(v);
        v2 = (m2 > v2 || !std::isfinite(m2)) ? m2 : v2;
    }
    return std::sqrt(v2);
}


void Foam::dem::demSolver::refresh()
{
    list_->build(cloud_, *domain_);
    step(0);
}


Foam::scalar Foam::dem::demSolver::solidFraction() const
{
    scalar Vs = 0;
    for (const scalar r : cloud_.radius)
    {
        Vs += 4.0/3.0*constant::mathematical::pi*pow3(r);
    }
    return Vs/domain_->volume();
}


void Foam::dem::demSolver::contacts
(
    DynamicList<labelPair>& pairs,
    labelList& wallContacts
) const
{
    const label n = cloud_.size();
    const label* off = list_->offsets();
    const label* nbr = list_->nbr();

    pairs.clear();
    wallContacts.setSize(n);
    wallContacts = 0;

    for (label i = 0; i < n; ++i)
    {
        for (label k = off[i]; k < off[i + 1]; ++k)
        {
            const label j = nbr[k];
            const vector d(domain_->minimumImage(cloud_.x[i] - cloud_.x[j]));
            if (magSqr(d) < sqr(cloud_.radius[i] + cloud_.radius[j]))
            {
                pairs.append(labelPair(i, j));
            }
        }
        forAll(wallAxis_, wi)
        {
            const scalar gap =
                wallSign_[wi]*(cloud_.x[i][wallAxis_[wi]] - wallPos_[wi]);
            if (gap < cloud_.radius[i])
            {
                ++wallContacts[i];
            }
        }
    }
}


void Foam::dem::demSolver::print(Ostream& os) const
{
    scalar Dmin = GREAT, Dmax = 0;
    for (const scalar r : cloud_.radius)
    {
        Dmin = min(Dmin, 2*r);
        Dmax = max(Dmax, 2*r);
    }

    os  << "    " << cloud_.size() << " spheres, D in [" << Dmin << ", "
        << Dmax << "] m, rho = " << rho_ << " kg/m^3, solid fraction "
        << solidFraction() << nl;
    domain_->print(os);
    model_->print(os);
    if (mag(gravity_) > 0)
    {
        os  << "    gravity " << gravity_ << " m/s^2" << nl;
    }
    os  << "    neighbour list: skin " << list_->skin() << " m ("
        << skinD_ << " Dmax), " << list_->nPairs() << " pairs listed,"
        << " particles sorted every " << sortInterval_ << " builds; "
        << nThreadsFor(cloud_.size()) << " thread(s) of "
        << omp_get_max_threads() << nl
        << "    contact time of the stiffest contact (" << stiffest_
        << "): t_c = " << tc_ << " s" << nl
        << "    time step dt = " << dt_ << " s = t_c/" << tc_/dt_ << nl;
}


void Foam::dem::demSolver::writeParticles(Ostream& os) const
{
    using namespace binaryState;
    const label n = cloud_.size();
    os.writeEntry("nParticles", n);
    os.writeEntry("nSteps", nSteps_);
    os.writeEntry("wallDisplacement", wallDisplacement_);
    os.writeEntry("wallForce", wallForce_);
    os.writeEntry("nPairContacts", nPairContacts_);
    os.writeEntry("nWallContacts", nWallContacts_);
    os.writeEntry("maxOverlap", maxOverlap_);
    forParticleBlocks
    (
        cloud_,
        [&](const char* key, const auto& list)
        {
            writeBlock(os, key, list.cdata(), n);
        }
    );
}


void Foam::dem::demSolver::writeContacts(Ostream& os) const
{
    list_->write(os);
}


void Foam::dem::demSolver::readParticles(Istream& is)
{
    using namespace binaryState;
    const label n = readEntry<label>(is, "nParticles");
    cloud_.setSize(n);
    nSteps_ = readEntry<label>(is, "nSteps");
    const List<vector> disp(readEntry<List<vector>>(is, "wallDisplacement"));
    if (disp.size() != wallDisplacement_.size())
    {
        FatalIOErrorInFunction(is)
            << "The saved state has " << disp.size() << " walls; the case"
            << " has " << wallDisplacement_.size() << exit(FatalIOError);
    }
    wallDisplacement_ = disp;
    wallForce_ = readEntry<List<vector>>(is, "wallForce");
    nPairContacts_ = readEntry<label>(is, "nPairContacts");
    nWallContacts_ = readEntry<label>(is, "nWallContacts");
    maxOverlap_ = readEntry<scalar>(is, "maxOverlap");

    forParticleBlocks
    (
        cloud_,
        [&](const char* key, auto& list)
        {
            readBlock(is, key, list.data(), n);
        }
    );
    cloud_.setMasses(rho_);
    checkExternal();
}


void Foam::dem::demSolver::readContacts(Istream& is)
{
    makeList();
    list_->read(is, cloud_.size());
    setTimeStep();
}


// ************************************************************************* //
