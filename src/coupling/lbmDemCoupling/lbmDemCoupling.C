/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "lbmDemCoupling.H"
#include "Pstream.H"
#include "inputChecks.H"
#include "IOmanip.H"
#include "Map.H"
#include "binaryState.H"
#include "addToRunTimeSelectionTable.H"
#include <chrono>
#include <vector>
#include <cmath>
#include <algorithm>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(lbmDemCoupling, 0);
    addToRunTimeSelectionTable(solverModule, lbmDemCoupling, dictionary);
}


namespace
{

double now()
{
    return std::chrono::duration<double>
    (
        std::chrono::steady_clock::now().time_since_epoch()
    ).count();
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class ModuleType>
ModuleType& Foam::lbmDemCoupling::lookupModule
(
    const word& key,
    const word& deflt
)
{
    const word moduleName(dict_.getOrDefault<word>(key, deflt));
    if (!runTime_.foundObject<ModuleType>(moduleName))
    {
        inputChecks::fatal
        (
            dict_, key,
            "The coupling needs the " + key + " module '" + moduleName
          + "' (type " + ModuleType::typeName + "), listed before the"
            " coupling in the modules of system/controlDict.\n"
            "    Modules of that type constructed: "
          + inputChecks::listText(runTime_.sortedNames<ModuleType>())
        );
    }
    return runTime_.lookupObjectRef<ModuleType>(moduleName);
}


Foam::scalar Foam::lbmDemCoupling::maxOverlap() const
{
    // The touching pairs from the particle module's neighbour list, which
    // it built when it read the particles (split: all particles gathered,
    // in id order, and the pairs by ids)
    const dem::particleCloud& c = particles_.allParticles();
    DynamicList<labelPair> pairs;
    labelList wallContacts;
    particles_.solver().contacts(pairs, wallContacts);

    scalar worst = 0;
    for (const labelPair& p : pairs)
    {
        const label i = p.first(), j = p.second();
        const vector r(particles_.domain().minimumImage(c.x[j] - c.x[i]));
        const scalar overlap = c.radius[i] + c.radius[j] - mag(r);
        worst = max(worst, overlap/(2*min(c.radius[i], c.radius[j])));
    }
    return worst;
}


void Foam::lbmDemCoupling::checkCase() const
{
    const lbm::latticeUnits& u = fluid_.units();
    const scalar dx = u.dx();
    const scalar tau = u.tau();

    // Resolution of the smallest particle (split: of all processes)
    const scalar minCells = inputChecks::getScalarOrDefault
    (
        dict_, "minCellsPerDiameter", 4, 1, GREAT
    );
    const dem::particleCloud& c = particles_.allParticles();
    if (c.size())
    {
        const scalar Dmin = 2*min(c.radius);
        if (Dmin/dx < minCells)
        {
            OStringStream os;
            os  << "The smallest particle (D = " << Dmin << " m) spans "
                << Dmin/dx << " cells of dx = " << dx << " m, below "
                << "minCellsPerDiameter " << minCells << "." << nl
                << "    Refine the fluid lattice: dx <= " << Dmin/minCells
                << " m (the drag error of partially saturated cells grows"
                << " quickly below 4 cells per diameter)";
            inputChecks::fatal(fluid_.dict(), "dx", os.str());
        }
    }

    // Relaxation time: the hydrodynamic radius shrinks with tau
    // (tau comes back from the time step: tau 1.5 as given reads
    // 1.5 + round-off)
    const scalar tauMax = 1.5;
    if (tau > tauMax*(1 + 1e-9))
    {
        OStringStream os;
        os  << "tau = " << tau << " is above " << tauMax << ", the largest"
            << " relaxation time accepted with particles (the drag of"
            << " partially saturated cells falls with tau: -5 % at 1.5,"
            << " -10 % at 3, 16 cells per diameter)." << nl
            << "    A value that works: tau 1 (deltaT = "
            << u.deltaTForTau(1.0) << " s)";
        inputChecks::fatal(fluid_.dict(), u.stepKey(), os.str());
    }

    // The lattice Mach number with particles (doc/stability.md, the
    // stability map of the shear cell): every run at Ma 0.3 was unstable;
    // at phi 0.55 Ma 0.1 was with tau 0.8 and 1.5 and with BGK; Ma 0.03
    // ran with every collision up to tau 0.8, at tau 1.5 only Ma 0.01
    const scalar Ma = u.Ma(fluid_.referenceSpeed());
    const scalar MaMax = 0.1, MaSafe = 0.03;
    if (c.size() && Ma > MaMax*(1 + 1e-9))
    {
        OStringStream os;
        os  << "The fastest wall moves at lattice Mach " << Ma << ", above "
            << MaMax << ", the largest accepted with particles: every"
            << " sheared suspension measured at Ma 0.3 became unstable, and"
            << " at phi 0.55 some at Ma 0.1 (doc/stability.md)." << nl
            << "    A value that works: Ma " << MaSafe << " (deltaT = "
            << u.deltaTForMa(MaSafe, fluid_.referenceSpeed()) << " s)";
        inputChecks::fatal(fluid_.dict(), u.stepKey(), os.str());
    }
    // Particles slower than the walls' Mach limit are not running away:
    // at phi 0.58 and 33 1/s a jammed packing moved a sphere at 100 times
    // the plates' speed (0.71 m/s, lattice Mach 0.06) and, let go on, ran
    // to the end with the fluid within 3 % of its density
    if (c.size())
    {
        OStringStream why;
        why << "the speed at lattice Mach " << MaMax
            << ", the walls' limit with particles";
        particles_.raiseSpeedLimit(MaMax/u.Ma(1.0), why.str());
    }
    if (c.size() && Ma > MaSafe*(1 + 1e-9))
    {
        WarningInFunction
            << "Lattice Mach " << Ma << " with particles: at phi 0.55 the"
            << " shear cell was unstable at Ma 0.1 with tau 0.8 and with"
            << " BGK; Ma " << MaSafe << " ran with every collision up to"
            << " tau 0.8 (doc/stability.md)" << endl;
    }
    if (c.size() && tau > 1 && Ma > 0.01*(1 + 1e-9))
    {
        WarningInFunction
            << "tau " << tau << " at lattice Mach " << Ma << " with"
            << " particles: at tau 1.5 the shear cell at phi 0.55 was"
            << " unstable from Ma 0.03, at phi 0.3 from Ma 0.1 (TRT);"
            << " tau <= 1 is safer (doc/stability.md)" << endl;
    }
    if (c.size() && fluid_.collision().type() == "BGK" && tau < 0.8)
    {
        WarningInFunction
            << "BGK at tau " << tau << " with particles: in the shear cell"
            << " at phi 0.3 its eta_r was 20-24 % (tau 0.55) and 71-131 %"
            << " (tau 0.506) above TRT's; use TRT, or tau >= 0.8"
            << " (doc/stability.md)" << endl;
    }

    // Dense packings (doc/stability.md): at the spheres' contacts the
    // fluid's density strays unless the lattice step resolves the contacts
    const scalar jammedContactSteps = 5.8;
    const scalar tc = particles_.solver().contactTime();
    if (c.size() && tc < jammedContactSteps*u.dt()*(1 - 1e-9))
    {
        const scalar phi = particles_.solver().solidFraction();
        if (phi >= 0.56)
        {
            WarningInFunction
                << "Solid fraction " << phi << " with the contact time t_c = "
                << tc/u.dt() << " lattice steps: frictional packings at phi"
                << " 0.57-0.60 with t_c 1.2 lattice steps strayed from the"
                << " fluid's density by up to 0.20-0.33 at the spheres'"
                << " contacts (the watchdog stops at 0.2), with "
                << jammedContactSteps << " by 0.13-0.18 (doc/stability.md)."
                << " A value that works: deltaT = " << tc/jammedContactSteps
                << " s" << endl;
        }
    }

    // Overlapping particles of the initial packing (a state a run wrote
    // carries the overlaps of its contacts, and its contact history)
    const scalar maxOverlapAllowed = inputChecks::getScalarOrDefault
    (
        dict_, "maxOverlap", 1e-3, 0, 1
    );
    const scalar overlap = maxOverlap();
    if (!particles_.restarted() && overlap > maxOverlapAllowed)
    {
        OStringStream os;
        os  << "Particles overlap at the start by up to " << overlap
            << " of the smaller diameter, above maxOverlap "
            << maxOverlapAllowed << "." << nl
            << "    Regenerate the packing (createParticles) or relax it"
            << " with the particles module alone first";
        inputChecks::fatal(dict_, "maxOverlap", os.str());
    }
}


void Foam::lbmDemCoupling::printSummary(const word& weightingName) const
{
    const scalar dx = fluid_.units().dx();
    const dem::particleCloud& c = particles_.allParticles();

    Info<< "Coupling (partially saturated cells) of " << fluid_.name()
        << " and " << particles_.name() << nl
        << "    solid fraction " << dict_.getOrDefault<word>("solidFraction", "planeCut")
        << ", weighting " << weightingName << nl
        << "    " << c.size() << " particles, D/dx in ["
        << (c.size() ? 2*min(c.radius)/dx : 0) << ", "
        << (c.size() ? 2*max(c.radius)/dx : 0) << "]" << nl;
    if (fixedParticles_)
    {
        Info<< "    particles fixed: positions and velocities as read" << nl;
    }
    if (lubrication_)
    {
        lubrication_->print(Info);
    }
    else
    {
        Info<< "    lubrication off" << nl;
    }
    if (particles_.split())
    {
        Info<< "    particles split between the processes: each imprints"
            << " its own and its ghosts (within "
            << particles_.solver().ghostCut() << " m of its block), whose"
            << " forces go to their owners" << nl;
    }
    if (solidFractionInterval_ > 1)
    {
        Info<< "    solid fractions computed every " << solidFractionInterval_
            << " lattice steps: between them the spheres keep their cells"
            << " (an approximation, doc/performance.md)" << nl;
    }
    Info<< "    slaved fluid "
        << (
               implicitSlaved_
             ? "implicit: accelerated with the spheres in their sub-steps"
             : "lagged: its inertia felt one lattice step late"
           ) << nl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::lbmDemCoupling::lbmDemCoupling
(
    const word& name,
    Time& runTime,
    const dictionary& moduleDict
)
:
    solverModule(name, runTime, moduleDict),
    fluid_(lookupModule<lbmFluid>("fluid", "fluid")),
    particles_(lookupModule<demParticles>("particles", "particles")),
    force_(),
    torque_(),
    nForced_(0),
    fixedParticles_(false),
    imprinted_(false),
    implicitSlaved_(true),
    slaved_(),
    lubricationWallForce_(fluid_.domain().walls().size(), Zero),
    solidFractionInterval_(1),
    coverAge_(1),
    coverIds_(),
    coverOrder_(),
    restartCover_(),
    seconds_{0, 0, 0, 0},
    reportSteps_(0)
{
    checkCase();

    fraction_ = coupling::solidFractionModel::New(dict_);

    const word weightingName = inputChecks::getChoice
    (
        dict_, "weighting", {"NobleTorczynski", "fraction"}, "NobleTorczynski"
    );
    imprint_ = coupling::particleImprint::New
    (
        fluid_.solver(),
        *fraction_,
        weightingName == "fraction"
      ? coupling::particleImprint::weighting::fraction
      : coupling::particleImprint::weighting::NobleTorczynski,
        fluid_.units().tau()
    );

    lubrication_ = coupling::lubricationModel::New
    (
        dict_, fluid_.units().nu()*fluid_.units().rho(), fluid_.units().dx()
    );

    fixedParticles_ =
        inputChecks::getChoice
        (
            dict_, "particleMotion", {"free", "fixed"}, "free"
        ) == "fixed";

    // Lubrication with the contacts at every DEM sub-step (for fixed
    // particles, which take no sub-steps, with the resolved forces)
    if (lubrication_ && !fixedParticles_)
    {
        lubricationForces_.reset
        (
            new coupling::lubricationForces
            (
                *lubrication_, particles_.domain().L(),
                particles_.domain().periodic(), lubricationWalls()
            )
        );
        particles_.setExtraForces(lubricationForces_.get());
    }

    implicitSlaved_ =
        inputChecks::getChoice
        (
            dict_, "slavedFluid", {"implicit", "lagged"}, "implicit"
        ) == "implicit";
    if (implicitSlaved_ && !fixedParticles_)
    {
        slaved_.attach(particles_.carrierCloud());
    }
    if (particles_.split())
    {
        checkSplit();
    }

    solidFractionInterval_ = inputChecks::getLabelOrDefault
    (
        dict_, "solidFractionInterval", 1, 1, 1000
    );
    if (solidFractionInterval_ > 1 && fluid_.domain().decomposition().decomposed())
    {
        inputChecks::fatal
        (
            dict_, "solidFractionInterval",
            "solidFractionInterval " + Foam::name(solidFractionInterval_)
          + " in a decomposed run: the kept geometry is for serial runs"
            " only.\n    A value that works: solidFractionInterval 1"
        );
    }
    coverAge_ = solidFractionInterval_;
    if
    (
        solidFractionInterval_ > 1
     && particles_.cloud().size()
     && particles_.solver().solidFraction() >= 0.5
    )
    {
        WarningInFunction
            << "solidFractionInterval " << solidFractionInterval_
            << " at solid fraction " << particles_.solver().solidFraction()
            << ": accurate below phi 0.5 (eta_r within 0.5 % at phi 0.3"
            << " up to 8 steps); at phi 0.55 eta_r rose in six of eight"
            << " packings at 8 steps (geometric mean x1.5, within their"
            << " scatter) and one of nine was stopped by the watchdog"
            << " (doc/performance.md). solidFractionInterval 1 is exact"
            << endl;
    }
    readState();

    // This module orders the steps of the two it couples
    fluid_.setDriver(name);
    particles_.setDriver(name);

    printSummary(weightingName);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::lbmDemCoupling::setDeltaT(const scalar deltaT)
{
    // DEM sub-steps per lattice step: from the contact time (auto), or given
    const entry* sub = dict_.findEntry("subCycles", keyType::LITERAL);
    const bool given =
        sub && sub->isStream() && sub->stream().size()
     && !(sub->stream()[0].isWord() && sub->stream()[0].wordToken() == "auto");
    if (given)
    {
        const label n = inputChecks::getLabelOrDefault
        (
            dict_, "subCycles", 1, 1, 1000000
        );
        if (!particles_.setSubCycles(n, deltaT))
        {
            OStringStream os;
            os  << "subCycles " << n << " gives DEM steps of " << deltaT/n
                << " s, above t_c/10 = "
                << 0.1*particles_.solver().contactTime() << " s." << nl
                << "    A value that works: subCycles "
                << label(std::ceil(deltaT/(0.02*particles_.solver().contactTime())))
                << " (t_c/50), or subCycles auto";
            inputChecks::fatal(dict_, "subCycles", os.str());
        }
    }

    Info<< "    coupling: " << particles_.nSubCycles()
        << " DEM sub-steps per lattice step (" << particles_.subDeltaT()
        << " s)" << nl;
}


void Foam::lbmDemCoupling::evolve()
{
    const lbm::latticeUnits& u = fluid_.units();
    const scalar dx = u.dx();
    const scalar dt = u.dt();
    const dem::particleCloud& c = particles_.cloud();

    // 1. Imprint the particles of time t (lattice units): moving ones
    //    plane by plane during the fluid step, while each plane is in
    //    cache; fixed ones once, into the solver's solid fields
    double t0 = now();
    if (!fixedParticles_)
    {
        imprintParticles(true);
    }
    else if (!imprinted_)
    {
        imprintParticles(false);
        imprinted_ = true;
    }

    // 2. One fluid step with partially saturated cells
    double t1 = now();
    fluid_.evolve();

    // 3. Hydrodynamic force and torque (SI), lubrication
    double t2 = now();
    particleForces();
    force_ *= u.forceUnit();
    torque_ *= u.forceUnit()*dx;

    if (lubrication_ && fixedParticles_)
    {
        lubricationWallForce_ = Zero;
        lubrication_->addForces
        (
            c.x, c.radius, c.v, c.omega,
            particles_.domain().L(), particles_.domain().periodic(),
            lubricationWalls(), force_, torque_, lubricationWallForce_,
            c.size()
        );
    }
    if (lubricationForces_)
    {
        lubricationForces_->reset();
    }

    particles_.externalForce() = force_;
    particles_.externalTorque() = torque_;

    // The slaved fluid accelerated with the spheres in their sub-steps
    const bool implicit = implicitSlaved_ && !fixedParticles_;
    if (implicit)
    {
        scalarField volume, moment, addedMass, addedInertia;
        slavedFluid(volume, moment);
        slaved_.beforeParticles
        (
            particles_.carrierCloud(), particles_.solver().nOwned(),
            volume, moment, u.rho(), dx, dt,
            particles_.externalForce(), particles_.externalTorque(),
            addedMass, addedInertia
        );
        particles_.setAddedInertia(addedMass, addedInertia);
    }

    // 4. The DEM sub-steps of this lattice step
    double t3 = now();
    if (!fixedParticles_)
    {
        particles_.evolve();

        // (the next imprint takes the ghosts' velocities at the end of
        // the step)
        particles_.updateGhosts();
    }
    if (implicit)
    {
        slaved_.afterParticles
        (
            particles_.carrierCloud(), particles_.solver().nOwned()
        );
    }
    if (lubricationForces_)
    {
        lubricationWallForce_ = lubricationForces_->meanWallForce();
        if (particles_.split())
        {
            Pstream::listCombineGather(lubricationWallForce_, plusEqOp<vector>());
            Pstream::listCombineScatter(lubricationWallForce_);
        }
    }
    double t4 = now();

    // The imprint and force parts done inside the fluid step's sweep
    double sweepImprint = 0, sweepForces = 0;
    imprint_->sweepSeconds(sweepImprint, sweepForces);

    seconds_[0] += t1 - t0 + sweepImprint;
    seconds_[1] += t2 - t1 - sweepImprint - sweepForces;
    seconds_[2] += t3 - t2 + sweepForces;
    seconds_[3] += t4 - t3;
    ++reportSteps_;
}


void Foam::lbmDemCoupling::imprintParticles(const bool byPlanes)
{
    const lbm::latticeUnits& u = fluid_.units();
    const scalar dx = u.dx();
    const scalar dt = u.dt();
    const dem::particleCloud& c = particles_.cloud();
    const lbm::latticeDomain& d = fluid_.domain();
    const labelVector& blocks = d.decomposition().blocks();

    if (!d.decomposition().decomposed())
    {
        if (byPlanes && keepCover())
        {
            // The cover's spheres, in its order, as they are now
            vectorField x(c.x/dx), v(c.v*(dt/dx)), omega(c.omega*dt);
            if (coverOrder_.size())
            {
                x = vectorField(x, coverOrder_);
                v = vectorField(v, coverOrder_);
                omega = vectorField(omega, coverOrder_);
            }
            if (restartCover_.size())
            {
                // Restarted within a cover's interval: its geometry again
                scalarField R(c.radius/dx);
                if (coverOrder_.size())
                {
                    R = scalarField(R, coverOrder_);
                }
                imprint_->remakeCover(restartCover_, R);
                restartCover_.clear();
            }
            imprint_->imprintKept(x, v, omega, byPlanes);
            ++coverAge_;
            return;
        }
        imprint_->imprint
        (
            c.x/dx, c.radius/dx, c.v*(dt/dx), c.omega*dt, byPlanes
        );
        coverIds_ = c.id;
        coverOrder_.clear();
        restartCover_.clear();
        coverAge_ = 1;
        return;
    }

    // In x and y: cell units from the block's first cell, with images one
    // box length either way across a split periodic direction (positions
    // are kept in the box). In z: the whole lattice's, which the imprint
    // takes for its block of planes as they are (sphereCover), so that a
    // split across z covers the cells bitwise as the serial run does. A
    // sphere reaches the block if its cells floor(x -+ R) do in every
    // split direction
    const labelVector& o = d.offset();
    const labelVector& ln = d.localN();
    const label nz = d.n().z();
    const bool zWraps = d.periodic()[2];
    int shifts[2][2];
    for (direction k = 0; k < 2; ++k)
    {
        const bool images = d.periodic()[k] && blocks[k] > 1;
        shifts[k][0] = images ? -1 : 0;
        shifts[k][1] = images ? 1 : 0;
    }
    auto reachesZ = [&](const scalar z, const scalar r)
    {
        if (blocks.z() == 1)
        {
            return true;
        }
        for (label k = label(std::floor(z - r)); k <= label(std::floor(z + r)); ++k)
        {
            const label kk = zWraps ? ((k % nz) + nz) % nz : k;
            if (kk >= o.z() && kk < o.z() + ln.z())
            {
                return true;
            }
        }
        return false;
    };

    DynamicList<label> which(c.size());
    DynamicList<vector> x(c.size());
    DynamicList<scalar> R(c.size());
    forAll(c.x, p)
    {
        const vector xc(c.x[p]/dx - vector(o.x(), o.y(), 0));
        const scalar r = c.radius[p]/dx;
        if (!reachesZ(xc.z(), r))
        {
            continue;
        }
        for (int i = shifts[0][0]; i <= shifts[0][1]; ++i)
        for (int j = shifts[1][0]; j <= shifts[1][1]; ++j)
        {
            const vector xi
            (
                xc + vector(i*scalar(d.n().x()), j*scalar(d.n().y()), 0)
            );
            bool reaches = true;
            for (direction m = 0; m < 2; ++m)
            {
                reaches = reaches &&
                (
                    blocks[m] == 1
                 || (
                        std::floor(xi[m] + r) >= 0
                     && std::floor(xi[m] - r) <= ln[m] - 1
                    )
                );
            }
            if (reaches)
            {
                which.append(p);
                x.append(xi);
                R.append(r);
            }
        }
    }

    blockParticle_.transfer(which);
    vectorField v(blockParticle_.size()), omega(blockParticle_.size());
    forAll(blockParticle_, k)
    {
        v[k] = c.v[blockParticle_[k]]*(dt/dx);
        omega[k] = c.omega[blockParticle_[k]]*dt;
    }
    imprint_->imprint(vectorField(x), scalarField(R), v, omega, byPlanes);
}


bool Foam::lbmDemCoupling::keepCover()
{
    const labelList& id = particles_.cloud().id;
    if (coverAge_ >= solidFractionInterval_ || id.size() != coverIds_.size())
    {
        return false;
    }
    coverOrder_.clear();
    if (id == coverIds_)
    {
        return true;
    }

    // Reordered by the DEM since the cover: find each of its particles
    Map<label> index(2*id.size());
    forAll(id, i)
    {
        index.insert(id[i], i);
    }
    labelList order(coverIds_.size());
    forAll(coverIds_, q)
    {
        const auto iter = index.cfind(coverIds_[q]);
        if (!iter.found())
        {
            return false;
        }
        order[q] = *iter;
    }
    coverOrder_.transfer(order);
    return true;
}


template<class Type>
void Foam::lbmDemCoupling::toParticleOrder(Field<Type>& values) const
{
    // (a fresh imprint clears coverOrder_: only a kept cover is reordered)
    if (coverOrder_.empty())
    {
        return;
    }
    Field<Type> ordered(values.size());
    forAll(coverOrder_, q)
    {
        ordered[coverOrder_[q]] = values[q];
    }
    values.transfer(ordered);
}


bool Foam::lbmDemCoupling::sumsInPlaneOrder() const
{
    // Split across a non-periodic z only: each sphere's parts lie on the
    // processes in rank order, as in the serial sum's plane order
    const lbm::latticeDomain& d = fluid_.domain();
    const labelVector& b = d.decomposition().blocks();
    return
        !particles_.split()
     && b.x() == 1 && b.y() == 1 && b.z() > 1 && !d.periodic()[2];
}


void Foam::lbmDemCoupling::checkSplit() const
{
    if (fixedParticles_)
    {
        inputChecks::fatal
        (
            dict_, "particleMotion",
            "particleMotion fixed with the particles split between the"
            " processes: fixed particles are imprinted once, whole.\n"
            "    Use decomposition replicated in "
          + particles_.dict().name() + " (the default of a coupled case)"
        );
    }

    // The ghosts must hold every sphere that reaches this block's cells
    // (the lattice's blocks are whole cells, up to one cell off the
    // particles' equal lengths) and every pair lubrication may see
    // before the next list build
    const dem::particleCloud& all = particles_.allParticles();
    const scalar Rmax = all.size() ? max(all.radius) : 0;
    const scalar dx = fluid_.units().dx();
    const scalar skin = particles_.solver().skin();
    const scalar hc = lubrication_ ? lubrication_->cutoff() : 0;
    const scalar need = max(Rmax + 2*dx, 2*Rmax + skin + hc);
    const scalar cut = particles_.solver().ghostCut();
    if (all.size() && cut < need*(1 - 1e-12))
    {
        OStringStream os;
        os  << "Ghosts kept within " << cut << " m of a block, below the "
            << need << " m the coupling needs (a sphere's radius and two"
            << " cells, or a contact pair, its skin and lubrication's"
            << " cut-off " << hc << " m)." << nl
            << "    A value that works: ghostMargin "
            << std::ceil(100*(need - 2*Rmax - skin)/(2*Rmax))/100;
        inputChecks::fatal(particles_.dict(), "ghostMargin", os.str());
    }
}


Foam::vector Foam::lbmDemCoupling::outstandingMomentum() const
{
    vector P = slaved_.outstanding
    (
        particles_.cloud(), particles_.solver().nOwned()
    );
    if (particles_.split())
    {
        reduce(P, sumOp<vector>());
    }
    return P;
}


template<class Type, class SumFunc>
void Foam::lbmDemCoupling::sumOverBlocks
(
    List<Type>& sums,
    const label n,
    const SumFunc& blockSums
) const
{
    // sums: n values per particle, in blocks of the particles
    const label nBlock = blockParticle_.size();
    const label nv = sums.size()/n;
    List<Field<Type>> parts(nv, Field<Type>(nBlock, Zero));

    if (sumsInPlaneOrder())
    {
        // The serial sum's order: process by process up the planes, each
        // adding its parts onto the sums of the planes below; the last
        // process's sums go to all
        const label me = Pstream::myProcNo();
        const label last = Pstream::nProcs() - 1;
        sums = Zero;
        if (me > 0)
        {
            IPstream is(Pstream::commsTypes::blocking, me - 1);
            is >> sums;
        }
        for (label v = 0; v < nv; ++v)
        {
            forAll(blockParticle_, k)
            {
                parts[v][k] = sums[v*n + blockParticle_[k]];
            }
        }
        blockSums(parts, true);
        for (label v = 0; v < nv; ++v)
        {
            forAll(blockParticle_, k)
            {
                sums[v*n + blockParticle_[k]] = parts[v][k];
            }
        }
        if (me < last)
        {
            OPstream os(Pstream::commsTypes::blocking, me + 1);
            os << sums;
        }
        // From the last process to the master, then to all
        if (me == last)
        {
            OPstream os(Pstream::commsTypes::blocking, 0);
            os << sums;
        }
        if (me == 0)
        {
            IPstream is(Pstream::commsTypes::blocking, last);
            is >> sums;
        }
        Pstream::scatter(sums);
        return;
    }

    // Otherwise: this block's sums of its own spheres and ghosts
    blockSums(parts, false);
    sums = Zero;
    for (label v = 0; v < nv; ++v)
    {
        forAll(blockParticle_, k)
        {
            sums[v*n + blockParticle_[k]] += parts[v][k];
        }
    }
    if (particles_.split())
    {
        // The ghosts' parts to their owners; a ghost keeps no sum
        const dem::particleExchange& ex = particles_.solver().exchange();
        const label nOwn = ex.nOwned();
        ex.addToOwners(sums, nv);
        for (label v = 0; v < nv; ++v)
        {
            SubList<Type>(sums, n - nOwn, v*n + nOwn) = Zero;
        }
        return;
    }

    // Replicated: summed over the processes in a tree, round-off apart
    Pstream::listCombineGather(sums, plusEqOp<Type>());
    Pstream::listCombineScatter(sums);
}


void Foam::lbmDemCoupling::particleForces()
{
    nForced_ = particles_.solver().nOwned();
    if (!fluid_.domain().decomposition().decomposed())
    {
        imprint_->forces(force_, torque_);
        toParticleOrder(force_);
        toParticleOrder(torque_);
        return;
    }

    // Force then torque of every particle
    const label n = particles_.cloud().size();
    List<vector> sums(2*n, Zero);
    sumOverBlocks
    (
        sums, n,
        [&](List<vectorField>& parts, const bool accumulate)
        {
            imprint_->forces(parts[0], parts[1], accumulate);
        }
    );
    force_ = SubList<vector>(sums, n, 0);
    torque_ = SubList<vector>(sums, n, n);
}


void Foam::lbmDemCoupling::slavedFluid
(
    scalarField& volume,
    scalarField& moment
) const
{
    if (!fluid_.domain().decomposition().decomposed())
    {
        imprint_->slavedFluid(volume, moment);
        toParticleOrder(volume);
        toParticleOrder(moment);
        return;
    }

    const label n = particles_.cloud().size();
    List<scalar> sums(2*n, scalar(0));
    sumOverBlocks
    (
        sums, n,
        [&](List<scalarField>& parts, const bool accumulate)
        {
            imprint_->slavedFluid(parts[0], parts[1], accumulate);
        }
    );
    volume = SubList<scalar>(sums, n, 0);
    moment = SubList<scalar>(sums, n, n);
}


Foam::List<Foam::coupling::lubricationModel::wall>
Foam::lbmDemCoupling::lubricationWalls() const
{
    const List<boxDomain::wall>& w = fluid_.domain().walls();
    List<coupling::lubricationModel::wall> walls(w.size());
    forAll(walls, wi)
    {
        walls[wi] = {w[wi].face, w[wi].U};
    }
    return walls;
}


bool Foam::lbmDemCoupling::readState()
{
    if (!isFile(statePath("state")))
    {
        return false;
    }
    readStateFile
    (
        "state",
        [&](Istream& is)
        {
            slaved_.read
            (
                is, particles_.carrierCloud(), particles_.solver().nOwned()
            );

            // The kept cover (a state from before it has none: the
            // geometry is computed at the first step)
            token t(is);
            if (!t.isWord() || t.wordToken() != "coverSteps")
            {
                return;
            }
            is.putBack(t);
            const label age = binaryState::readEntry<label>(is, "coverSteps");
            const label n = binaryState::readEntry<label>(is, "coverParticles");
            if (n < 0 || age < 1)
            {
                FatalIOErrorInFunction(is)
                    << "coverSteps " << age << " and coverParticles " << n
                    << ": expected at least 1 and 0" << exit(FatalIOError);
            }
            labelList ids(n);
            vectorField centres(n);
            binaryState::readBlock(is, "coverIds", ids.data(), n);
            binaryState::readBlock(is, "coverCentres", centres.data(), n);
            if (n && age < solidFractionInterval_)
            {
                coverAge_ = age;
                coverIds_.transfer(ids);
                restartCover_.transfer(centres);
            }
        }
    );
    return true;
}


bool Foam::lbmDemCoupling::writeState() const
{
    // (also with the slaved fluid lagged, whose state is empty: every
    // module writes into every time directory)
    writeStateFile
    (
        "state", "couplingState",
        [&](Ostream& os)
        {
            slaved_.write
            (
                os, particles_.cloud(), particles_.solver().nOwned(),
                !particles_.split()
            );

            // A cover still kept at the next step: its step count, its
            // particles and centres, for a restart to remake it
            const bool keep =
                coverAge_ < solidFractionInterval_
             && imprint_->coverCentres().size() == coverIds_.size();
            const vectorField& centres =
                keep ? imprint_->coverCentres() : vectorField::null();
            const labelList& ids = keep ? coverIds_ : labelList::null();
            os.writeEntry("coverSteps", keep ? coverAge_ : solidFractionInterval_);
            os.writeEntry("coverParticles", ids.size());
            binaryState::writeBlock(os, "coverIds", ids.cdata(), ids.size());
            binaryState::writeBlock
            (
                os, "coverCentres", centres.cdata(), centres.size()
            );
        }
    );
    return true;
}


void Foam::lbmDemCoupling::joinStates
(
    const UPtrList<Istream>& parts,
    Ostream& os
)
{
    coupling::slavedFluidInertia::join(parts, os);

    // A parallel run keeps no cover (solidFractionInterval 1): its entries
    // as writeState gives them
    label age = 1;
    forAll(parts, r)
    {
        Istream& is = const_cast<Istream&>(parts[r]);
        age = binaryState::readEntry<label>(is, "coverSteps");
        if (binaryState::readEntry<label>(is, "coverParticles") != 0)
        {
            FatalIOErrorInFunction(is)
                << "A kept cover of the spheres in a parallel run's state"
                << exit(FatalIOError);
        }
    }
    os.writeEntry("coverSteps", age);
    os.writeEntry("coverParticles", label(0));
    binaryState::writeBlock(os, "coverIds", labelList::null().cdata(), 0);
    binaryState::writeBlock(os, "coverCentres", vectorField::null().cdata(), 0);
}


Foam::tmp<Foam::scalarField> Foam::lbmDemCoupling::solidFraction() const
{
    tmp<scalarField> tgamma(new scalarField);
    scalarField& gamma = tgamma.ref();
    imprint_->coveredFractions(gamma);
    for (scalar& g : gamma)
    {
        g = min(g, scalar(1));
    }
    return tgamma;
}


Foam::FixedList<Foam::scalar, 4> Foam::lbmDemCoupling::stepSeconds() const
{
    FixedList<scalar, 4> s(Zero);
    for (label i = 0; reportSteps_ > 0 && i < 4; ++i)
    {
        s[i] = seconds_[i]/reportSteps_;
    }
    return s;
}


void Foam::lbmDemCoupling::report(Ostream& os) const
{
    const FixedList<scalar, 4> perStep = stepSeconds();
    const scalar total = perStep[0] + perStep[1] + perStep[2] + perStep[3];
    const lbm::latticeDomain& d = fluid_.domain();

    os  << "covered cells " << returnReduce(imprint_->nCovered(), sumOp<label>())
        << ", solid fraction "
        << returnReduce(imprint_->solidVolume(), sumOp<scalar>())/d.nCells();
    if (total > 0)
    {
        const char* parts[4] = {"imprint", "fluid", "forces", "particles"};
        os  << ", ms per step:" << setprecision(3);
        for (label i = 0; i < 4; ++i)
        {
            os  << (i ? ", " : " ") << parts[i] << ' '
                << 1e3*perStep[i] << " ("
                << 100*perStep[i]/total << "%)";
        }
        os  << setprecision(6);
    }

    for (scalar& s : seconds_)
    {
        s = 0;
    }
    reportSteps_ = 0;
}


// ************************************************************************* //
