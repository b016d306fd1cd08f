/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "demSolver.H"
#include "binaryState.H"
#include "inputChecks.H"
#include "OStringStream.H"
#include "mathematicalConstants.H"
#include "PstreamReduceOps.H"
#include "PstreamBuffers.H"
#include "UIPstream.H"
#include "UOPstream.H"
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


// The particle state's entries before the per-particle arrays
struct stateHeader
{
    Foam::label n = 0;
    Foam::label nSteps = 0;
    Foam::List<Foam::vector> wallDisplacement;
    Foam::List<Foam::vector> wallForce;
    Foam::label nPairContacts = 0;
    Foam::label nWallContacts = 0;
    Foam::scalar maxOverlap = 0;

    void write(Foam::Ostream& os) const
    {
        os.writeEntry("nParticles", n);
        os.writeEntry("nSteps", nSteps);
        os.writeEntry("wallDisplacement", wallDisplacement);
        os.writeEntry("wallForce", wallForce);
        os.writeEntry("nPairContacts", nPairContacts);
        os.writeEntry("nWallContacts", nWallContacts);
        os.writeEntry("maxOverlap", maxOverlap);
    }

    void read(Foam::Istream& is)
    {
        using namespace Foam::binaryState;
        n = readEntry<Foam::label>(is, "nParticles");
        nSteps = readEntry<Foam::label>(is, "nSteps");
        wallDisplacement =
            readEntry<Foam::List<Foam::vector>>(is, "wallDisplacement");
        wallForce = readEntry<Foam::List<Foam::vector>>(is, "wallForce");
        nPairContacts = readEntry<Foam::label>(is, "nPairContacts");
        nWallContacts = readEntry<Foam::label>(is, "nWallContacts");
        maxOverlap = readEntry<Foam::scalar>(is, "maxOverlap");
    }
};


// The first n particles' arrays of the state, and back
void writeParticleArrays
(
    Foam::Ostream& os,
    const Foam::dem::particleCloud& c,
    const Foam::label n
)
{
    forParticleBlocks
    (
        c,
        [&](const char* key, const auto& list)
        {
            Foam::binaryState::writeBlock(os, key, list.cdata(), n);
        }
    );
}


void readParticleArrays(Foam::Istream& is, Foam::dem::particleCloud& c)
{
    const Foam::label n = c.size();
    forParticleBlocks
    (
        c,
        [&](const char* key, auto& list)
        {
            Foam::binaryState::readBlock(is, key, list.data(), n);
        }
    );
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
    // The lightest and the heaviest particle (over all processes when
    // decomposed; the mass grows with the radius)
    const label n = nOwned();
    label iLight = 0, iHeavy = 0;
    for (label i = 0; i < n; ++i)
    {
        if (cloud_.mass[i] < cloud_.mass[iLight]) iLight = i;
        if (cloud_.mass[i] > cloud_.mass[iHeavy]) iHeavy = i;
    }
    scalar m[2] = {GREAT, -GREAT}, r[2] = {GREAT, -GREAT};
    if (n > 0)
    {
        m[0] = cloud_.mass[iLight];
        r[0] = cloud_.radius[iLight];
        m[1] = cloud_.mass[iHeavy];
        r[1] = cloud_.radius[iHeavy];
    }
    label nAll = n;
    if (exchange_)
    {
        reduce(m[0], minOp<scalar>());
        reduce(r[0], minOp<scalar>());
        reduce(m[1], maxOp<scalar>());
        reduce(r[1], maxOp<scalar>());
        reduce(nAll, sumOp<label>());
    }

    tc_ = GREAT;
    stiffest_ = word::null;
    if (nAll > 0)
    {
        for (const label a : {0, 1})
        {
            for (const label b : {0, 1})
            {
                const scalar t = model_->contactTime(m[a], r[a], m[b], r[b]);
                if (t < tc_)
                {
                    tc_ = t;
                    stiffest_ = "particle-particle";
                }
            }
            forAll(domain_->walls(), wi)
            {
                const scalar t = model_->wallContactTime(wi, m[a], r[a]);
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
    if (exchange_)
    {
        reduce(Dmax, maxOp<scalar>());
    }
    list_.reset(new neighbourList(skinD_*Dmax, sortInterval_));
    ghostCut_ = max(ghostCut_, (1 + skinD_ + ghostMarginD_)*Dmax);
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
    s.nOwned = nOwned();
    s.id = cloud_.id.cdata();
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
    s.image = domain_->image();
    s.nWalls = wallAxis_.size();
    s.wallAxis = wallAxis_.cdata();
    s.wallPos = wallPos_.cdata();
    s.wallSign = wallSign_.cdata();
    s.wallU = wallU_.cdata();
    s.wallForce = wallForce_.data();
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
    splitRead_(false),
    exchange_(),
    ghostCut_(0),
    ghostMarginD_(0),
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


void Foam::dem::demSolver::decompose(const boxDecomposition& decomposition)
{
    if (decomposition.decomposed())
    {
        exchange_.reset(new particleExchange(*domain_, decomposition));
    }
}


void Foam::dem::demSolver::rebuildDecomposed(const bool initial)
{
    List<vectorField>& wallHist = list_->wallHistories();
    pairHistories byId;
    if (initial)
    {
        // (a whole state read: its contacts' histories by id)
        list_->historiesById(cloud_, cloud_.size(), byId);
        exchange_->keepOwned(cloud_, wallHist);
    }
    else
    {
        list_->historiesById(cloud_, exchange_->nOwned(), byId);
        exchange_->migrate(cloud_, wallHist, byId);
    }
    if (list_->sortDue())
    {
        list_->sortByCell(cloud_, *domain_);
    }
    exchange_->makeGhosts(cloud_, wallHist, ghostCut_);

    const int nT = nThreadsFor(cloud_.size());
    if (nT > 1)
    {
        #pragma omp parallel num_threads(nT)
        list_->build(cloud_, *domain_, byId);
    }
    else
    {
        list_->build(cloud_, *domain_, byId);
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
    if (exchange_)
    {
        rebuildDecomposed(true);
    }
    else
    {
        list_->build(cloud_, *domain_);
    }
    setTimeStep();

    // Forces of the initial state, no history increment
    step(0);
    nSteps_ = 0;
}


void Foam::dem::demSolver::step(const scalar dt)
{
    if (exchange_)
    {
        stepDecomposed(dt);
        return;
    }

    const label nWalls = wallAxis_.size();

    // The kernel's view of the arrays (refreshed after a rebuild, which
    // reorders the particles)
    List<vector*> wallHist(nWalls);
    contactData s;
    setArrays(s, wallHist);
    s.dt = dt;
    s.updateHistory = (dt > 0);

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

    finishStep(s, dt);
}


void Foam::dem::demSolver::finishStep(contactData& s, const scalar dt)
{
    model_->mergeStatistics(s);
    nPairContacts_ = s.nPairContacts;
    nWallContacts_ = s.nWallContacts;
    maxOverlap_ = s.maxOverlapRatio;

    // (with extra forces the second kick follows them)
    if (extra_)
    {
        extra_->add(cloud_, nOwned(), cloud_.f, cloud_.torque);
        if (dt > 0)
        {
            kick(0, nOwned(), 0.5*dt);
        }
    }

    if (dt > 0)
    {
        ++nSteps_;
    }
}


void Foam::dem::demSolver::stepDecomposed(const scalar dt)
{
    const label nWalls = wallAxis_.size();
    List<vector*> wallHist(nWalls);
    contactData s;
    setArrays(s, wallHist);
    s.dt = dt;
    s.updateHistory = (dt > 0);

    // The threads' ranges of own particles (the list's ranges cover the
    // ghosts' rows too)
    auto own = [&](const label i) { return min(i, s.nOwned); };

    if (dt > 0)
    {
        const int nT = s.threadStart->size() - 1;
        std::vector<scalar> d2(nT, 0);
        auto drift = [&]()
        {
            const int t = omp_get_thread_num();
            d2[t] = kickDrift
            (
                own((*s.threadStart)[t]), own((*s.threadStart)[t + 1]), dt
            );
        };
        if (nT > 1)
        {
            #pragma omp parallel num_threads(nT)
            drift();
        }
        else
        {
            drift();
        }

        // The rebuild decision of all processes: 2 a non-finite position
        // somewhere, 1 a particle moved more than skin/2
        const bool expired = listExpired(d2);
        label flag = nonFinite_ ? 2 : (expired ? 1 : 0);
        reduce(flag, maxOp<label>());
        forAll(wallDisplacement_, wi)
        {
            wallDisplacement_[wi] += dt*wallU_[wi];
        }
        if (flag == 2)
        {
            nonFinite_ = true;
            return;     // on every process: the watchdog stops the run
        }
        if (flag == 1)
        {
            rebuildDecomposed(false);
            setArrays(s, wallHist);
        }
        else
        {
            exchange_->updateGhosts(cloud_);
        }
    }

    const int nT = s.threadStart->size() - 1;
    model_->prepare(nT, nWalls);
    auto forces = [&]()
    {
        const int t = omp_get_thread_num();
        initForces(s, (*s.threadStart)[t], (*s.threadStart)[t + 1]);
        model_->threadForces(s, t);
        #pragma omp barrier
        model_->applySpills(s, t);
        if (dt > 0 && !extra_)
        {
            kick(own((*s.threadStart)[t]), own((*s.threadStart)[t + 1]), 0.5*dt);
        }
    };
    if (nT > 1)
    {
        #pragma omp parallel num_threads(nT)
        forces();
    }
    else
    {
        forces();
    }

    // (decomposed: this process's share, which the module sums)
    finishStep(s, dt);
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
            external_,
            autoPtr<particleExchange>
            (
                exchange_ ? new particleExchange(*exchange_) : nullptr
            ),
            nPairContacts_, nWallContacts_, maxOverlap_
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
    exchange_.reset
    (
        s.exchange ? new particleExchange(*s.exchange) : nullptr
    );
    nPairContacts_ = s.nPairContacts;
    nWallContacts_ = s.nWallContacts;
    maxOverlap_ = s.maxOverlap;
    nonFinite_ = false;
}


Foam::scalar Foam::dem::demSolver::maxSpeed() const
{
    scalar v2 = 0;
    for (label i = 0; i < nOwned(); ++i)
    {
        const scalar m2 = magSqr(cloud_.v[i]);
        v2 = (m2 > v2 || !std::isfinite(m2)) ? m2 : v2;
    }
    return std::sqrt(v2);
}


void Foam::dem::demSolver::refresh()
{
    if (exchange_)
    {
        rebuildDecomposed(false);
    }
    else
    {
        list_->build(cloud_, *domain_);
    }
    step(0);
}


Foam::scalar Foam::dem::demSolver::solidFraction() const
{
    scalar Vs = 0;
    for (label i = 0; i < nOwned(); ++i)
    {
        Vs += 4.0/3.0*constant::mathematical::pi*pow3(cloud_.radius[i]);
    }
    if (exchange_)
    {
        reduce(Vs, sumOp<scalar>());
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

    if (exchange_)
    {
        contactsDecomposed(pairs, wallContacts);
        return;
    }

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


void Foam::dem::demSolver::contactsDecomposed
(
    DynamicList<labelPair>& pairs,
    labelList& wallContacts
) const
{
    // This process's share by ids (a pair with a ghost on the process of
    // the lower id, as the kernel counts it), then all processes' shares
    const label nOwn = nOwned();
    const label* off = list_->offsets();
    const label* nbr = list_->nbr();
    const labelList& id = cloud_.id;
    const label me = Pstream::myProcNo();

    List<List<labelPair>> procPairs(Pstream::nProcs());
    List<labelList> procWall(Pstream::nProcs());
    DynamicList<labelPair> own;
    for (label i = 0; i < cloud_.size(); ++i)
    {
        for (label k = off[i]; k < off[i + 1]; ++k)
        {
            const label j = nbr[k];
            const bool counted =
                j < nOwn
              ? (i < nOwn || id[j] < id[i])
              : (i < nOwn && id[i] < id[j]);
            const vector d(domain_->minimumImage(cloud_.x[i] - cloud_.x[j]));
            if
            (
                counted
             && magSqr(d) < sqr(cloud_.radius[i] + cloud_.radius[j])
            )
            {
                own.append(labelPair(id[i], id[j]));
            }
        }
    }
    procPairs[me].transfer(own);
    labelList& w = procWall[me];
    w.setSize(2*nOwn);
    for (label i = 0; i < nOwn; ++i)
    {
        label c = 0;
        forAll(wallAxis_, wi)
        {
            const scalar gap =
                wallSign_[wi]*(cloud_.x[i][wallAxis_[wi]] - wallPos_[wi]);
            c += gap < cloud_.radius[i];
        }
        w[2*i] = id[i];
        w[2*i + 1] = c;
    }
    Pstream::gatherList(procPairs);
    Pstream::scatterList(procPairs);
    Pstream::gatherList(procWall);
    Pstream::scatterList(procWall);

    pairs.clear();
    for (const List<labelPair>& pp : procPairs)
    {
        pairs.append(pp);
    }
    wallContacts.setSize(nParticles());
    wallContacts = 0;
    for (const labelList& pw : procWall)
    {
        for (label k = 0; k < pw.size(); k += 2)
        {
            wallContacts[pw[k]] = pw[k + 1];
        }
    }
}


Foam::label Foam::dem::demSolver::nParticles() const
{
    label n = nOwned();
    if (exchange_)
    {
        reduce(n, sumOp<label>());
    }
    return n;
}


Foam::scalar Foam::dem::demSolver::kineticEnergy() const
{
    scalar e = 0;
    for (label i = 0; i < nOwned(); ++i)
    {
        e += 0.5*cloud_.mass[i]*magSqr(cloud_.v[i])
           + 0.5/cloud_.invInertia[i]*magSqr(cloud_.omega[i]);
    }
    if (exchange_)
    {
        reduce(e, sumOp<scalar>());
    }
    return e;
}


void Foam::dem::demSolver::gather(particleCloud& all) const
{
    const label nOwn = nOwned();
    particleCloud own(cloud_);
    own.reorder(identity(nOwn));
    own.carriedScalars.clear();     // (other modules' values stay theirs)
    own.carriedVectors.clear();
    List<particleCloud> parts(Pstream::nProcs());
    parts[Pstream::myProcNo()] = own;
    if (exchange_)
    {
        // Every process's own particles to every other
        PstreamBuffers bufs(Pstream::commsTypes::nonBlocking);
        for (label r = 0; r < Pstream::nProcs(); ++r)
        {
            if (r != Pstream::myProcNo())
            {
                UOPstream os(r, bufs);
                own.forEachArray([&](const auto& a) { os << a; });
            }
        }
        bufs.finishedSends();
        for (label r = 0; r < Pstream::nProcs(); ++r)
        {
            if (r != Pstream::myProcNo())
            {
                UIPstream is(r, bufs);
                parts[r].forEachArray([&](auto& a) { is >> a; });
            }
        }
    }
    particleCloud joined;
    for (const particleCloud& p : parts)
    {
        joined.append(p);
    }
    labelList order(joined.size());
    forAll(joined.id, i)
    {
        order[joined.id[i]] = i;
    }
    joined.reorder(order);
    all = std::move(joined);
}


void Foam::dem::demSolver::print(Ostream& os) const
{
    scalar Dmin = GREAT, Dmax = 0;
    for (const scalar r : cloud_.radius)
    {
        Dmin = min(Dmin, 2*r);
        Dmax = max(Dmax, 2*r);
    }
    label n = nOwned(), nPairs = list_->nPairs();
    if (exchange_)
    {
        reduce(Dmin, minOp<scalar>());
        reduce(Dmax, maxOp<scalar>());
        reduce(n, sumOp<label>());
        reduce(nPairs, sumOp<label>());
    }
    const scalar phi = solidFraction();

    os  << "    " << n << " spheres, D in [" << Dmin << ", "
        << Dmax << "] m, rho = " << rho_ << " kg/m^3, solid fraction "
        << phi << nl;
    if (exchange_)
    {
        exchange_->print(os, cloud_);
    }
    domain_->print(os);
    model_->print(os);
    if (mag(gravity_) > 0)
    {
        os  << "    gravity " << gravity_ << " m/s^2" << nl;
    }
    os  << "    neighbour list: skin " << list_->skin() << " m ("
        << skinD_ << " Dmax), " << nPairs << " pairs listed,"
        << " particles sorted every " << sortInterval_ << " builds; "
        << nThreadsFor(cloud_.size()) << " thread(s) of "
        << omp_get_max_threads() << nl
        << "    contact time of the stiffest contact (" << stiffest_
        << "): t_c = " << tc_ << " s" << nl
        << "    time step dt = " << dt_ << " s = t_c/" << tc_/dt_ << nl;
}


void Foam::dem::demSolver::writeParticles(Ostream& os) const
{
    // (decomposed: this process's own particles)
    stateHeader h;
    h.n = nOwned();
    h.nSteps = nSteps_;
    h.wallDisplacement = wallDisplacement_;
    h.wallForce = wallForce_;
    h.nPairContacts = nPairContacts_;
    h.nWallContacts = nWallContacts_;
    h.maxOverlap = maxOverlap_;
    h.write(os);
    writeParticleArrays(os, cloud_, h.n);
}


void Foam::dem::demSolver::writeContacts(Ostream& os) const
{
    list_->write(os);
}


void Foam::dem::demSolver::readParticles(Istream& is)
{
    stateHeader h;
    h.read(is);
    if (h.wallDisplacement.size() != wallDisplacement_.size())
    {
        FatalIOErrorInFunction(is)
            << "The saved state has " << h.wallDisplacement.size()
            << " walls; the case has " << wallDisplacement_.size()
            << exit(FatalIOError);
    }
    cloud_.setSize(h.n);
    nSteps_ = h.nSteps;
    wallDisplacement_ = h.wallDisplacement;
    wallForce_ = h.wallForce;
    nPairContacts_ = h.nPairContacts;
    nWallContacts_ = h.nWallContacts;
    maxOverlap_ = h.maxOverlap;
    readParticleArrays(is, cloud_);
    cloud_.setMasses(rho_);
    checkExternal();
}


void Foam::dem::demSolver::joinStates
(
    const UPtrList<Istream>& states,
    const UPtrList<Istream>& splits,
    const UPtrList<Istream>& contacts,
    Ostream& state,
    Ostream& contactsById
)
{
    using namespace binaryState;
    const label nProcs = states.size();
    List<stateHeader> heads(nProcs);
    List<particleCloud> clouds(nProcs);
    List<labelListList> sendTo(nProcs);
    forAll(heads, p)
    {
        Istream& is = const_cast<Istream&>(states[p]);
        heads[p].read(is);
        clouds[p].setSize(heads[p].n);
        readParticleArrays(is, clouds[p]);

        Istream& ss = const_cast<Istream&>(splits[p]);
        readEntry<labelVector>(ss, "blocks");
        const label np = readEntry<label>(ss, "nProcs");
        readEntry<label>(ss, "nOwned");
        sendTo[p] = readEntry<labelListList>(ss, "sendTo");
        if (np != nProcs || heads[p].nSteps != heads[0].nSteps)
        {
            FatalIOErrorInFunction(ss)
                << "Processor " << p << "'s particles are of a run on " << np
                << " processes at DEM step " << heads[p].nSteps << "; the"
                << " first's of " << nProcs << " processes at step "
                << heads[0].nSteps << exit(FatalIOError);
        }
    }

    // The whole state: particles in id order, wall forces and counts summed
    stateHeader whole(heads[0]);
    whole.n = 0;
    whole.wallForce = Zero;
    whole.nPairContacts = whole.nWallContacts = 0;
    particleCloud all;
    for (label p = 0; p < nProcs; ++p)
    {
        whole.n += heads[p].n;
        forAll(whole.wallForce, wi)
        {
            whole.wallForce[wi] += heads[p].wallForce[wi];
        }
        whole.nPairContacts += heads[p].nPairContacts;
        whole.nWallContacts += heads[p].nWallContacts;
        whole.maxOverlap = max(whole.maxOverlap, heads[p].maxOverlap);
        all.append(clouds[p]);
    }
    labelList order(whole.n, -1);
    forAll(all.id, i)
    {
        if (all.id[i] < 0 || all.id[i] >= whole.n || order[all.id[i]] >= 0)
        {
            FatalErrorInFunction
                << "Particle id " << all.id[i] << " is not one of 0 .. "
                << whole.n - 1 << " once: the processors' states do not"
                << " belong together" << exit(FatalError);
        }
        order[all.id[i]] = i;
    }
    all.reorder(order);
    whole.write(state);
    writeParticleArrays(state, all, whole.n);

    // The contact histories by ids: each process's list over its own
    // particles and its ghosts (which came from the other processes in
    // rank order, sendTo's particles of each)
    const label nWalls = whole.wallDisplacement.size();
    pairHistories byId;
    List<vectorField> wallHist(nWalls, vectorField(whole.n, Zero));
    label nBuilds = 0;
    for (label p = 0; p < nProcs; ++p)
    {
        particleCloud ids;
        ids.id = clouds[p].id;
        for (label r = 0; r < nProcs; ++r)
        {
            if (r != p)
            {
                for (const label i : sendTo[r][p])
                {
                    ids.id.append(clouds[r].id[i]);
                }
            }
        }
        neighbourList list(0, 0);
        list.setSizes(ids.id.size(), nWalls);
        list.read(const_cast<Istream&>(contacts[p]), ids.id.size());
        list.historiesById(ids, heads[p].n, byId);
        nBuilds = max(nBuilds, list.nBuilds());
        for (label wi = 0; wi < nWalls; ++wi)
        {
            for (label i = 0; i < heads[p].n; ++i)
            {
                wallHist[wi][ids.id[i]] = list.wallHistory(wi)[i];
            }
        }
    }
    labelList a(byId.size()), b(byId.size());
    List<vector> h(byId.size());
    label k = 0;
    for (const auto& rec : byId)
    {
        a[k] = label(rec.first & 0xffffffffu);
        b[k] = label(rec.first >> 32);
        h[k] = rec.second;
        ++k;
    }
    contactsById.writeEntry("byId", nBuilds);
    contactsById.writeEntry("nPairs", byId.size());
    contactsById.writeEntry("nWalls", nWalls);
    writeBlock(contactsById, "a", a.cdata(), a.size());
    writeBlock(contactsById, "b", b.cdata(), b.size());
    writeBlock(contactsById, "history", h.cdata(), h.size());
    for (const vectorField& w : wallHist)
    {
        writeBlock(contactsById, "wallHistory", w.cdata(), w.size());
    }
}


void Foam::dem::demSolver::readContacts(Istream& is)
{
    makeList();

    // Histories by ids (a split run's states joined): the list anew
    token t(is);
    if (t.isWord() && t.wordToken() == "byId")
    {
        using namespace binaryState;
        label nBuilds;
        is >> nBuilds;
        endStatement(is);
        list_->setBuilds(nBuilds);
        const label nPairs = readEntry<label>(is, "nPairs");
        const label nWalls = readEntry<label>(is, "nWalls");
        if (nWalls != wallAxis_.size())
        {
            FatalIOErrorInFunction(is)
                << "The saved contacts are for " << nWalls << " walls; the"
                << " case has " << wallAxis_.size() << exit(FatalIOError);
        }
        labelList a(nPairs), b(nPairs);
        List<vector> h(nPairs);
        readBlock(is, "a", a.data(), nPairs);
        readBlock(is, "b", b.data(), nPairs);
        readBlock(is, "history", h.data(), nPairs);
        pairHistories byId;
        forAll(a, k)
        {
            byId[pairKey(a[k], b[k])] = h[k];
        }
        // (the wall histories in id order, the particles too)
        labelList at(cloud_.size());
        forAll(cloud_.id, i)
        {
            at[cloud_.id[i]] = i;
        }
        for (label wi = 0; wi < nWalls; ++wi)
        {
            vectorField w(cloud_.size());
            readBlock(is, "wallHistory", w.data(), w.size());
            forAll(w, k)
            {
                list_->wallHistory(wi)[at[k]] = w[k];
            }
        }
        if (exchange_)
        {
            list_->build(cloud_, *domain_, byId);
            rebuildDecomposed(true);
        }
        else
        {
            list_->build(cloud_, *domain_, byId);
        }
        splitRead_ = false;
        setTimeStep();
        return;
    }
    is.putBack(t);

    list_->read(is, cloud_.size());
    if (exchange_ && !splitRead_)
    {
        // A whole state: this process's part of it, its ghosts and list
        rebuildDecomposed(true);
    }
    splitRead_ = false;
    setTimeStep();
}


void Foam::dem::demSolver::writeSplit(Ostream& os) const
{
    exchange_->write(os);
}


void Foam::dem::demSolver::readSplit(Istream& is)
{
    makeList();
    exchange_->restore(is, cloud_);
    splitRead_ = true;
}


// ************************************************************************* //
