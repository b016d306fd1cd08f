/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "demParticles.H"
#include "Pstream.H"
#include "particleFile.H"
#include "inputChecks.H"
#include "addToRunTimeSelectionTable.H"
#include "IOmanip.H"
#include "PstreamReduceOps.H"
#include "boxDecomposition.H"
#include <chrono>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(demParticles, 0);
    addToRunTimeSelectionTable(solverModule, demParticles, dictionary);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::demParticles::demParticles
(
    const word& name,
    Time& runTime,
    const dictionary& moduleDict
)
:
    solverModule(name, runTime, moduleDict),
    solver_(dict_, boxDomain::read(runTime, &dict_)),
    restarted_(false),
    nSub_(1),
    dtSub_(0),
    wallForceMean_(solver_.domain().walls().size(), Zero),
    watchMaxOverlap_
    (
        inputChecks::getScalarOrDefault
        (
            dict_.subOrEmptyDict("watchdog"), "maxOverlap", 0.2, 0, 1, true,
            "Overlap/D that stops the run (contact laws meaningless beyond)"
        )
    ),
    watchMaxSpeed_
    (
        inputChecks::getScalarOrDefault
        (
            dict_.subOrEmptyDict("watchdog"), "maxSpeed", 0, 0, GREAT, false,
            "Speed (m/s) that stops the run; 0: 100 times the fastest wall"
            " or initial particle"
        )
    ),
    speedLimitGiven_(false),
    snapshotInterval_
    (
        inputChecks::getLabelOrDefault
        (
            dict_.subOrEmptyDict("watchdog"), "snapshotInterval", 1000, 0,
            labelMax
        )
    ),
    overlapWarning_
    (
        inputChecks::getScalarOrDefault
        (
            dict_, "overlapWarning", 0.05, 0, 1, true,
            "Overlap/D beyond which the log reports overlaps"
        )
    ),
    maxOverlapInterval_(0),
    maxOverlapRun_(0),
    nOverlapSteps_(0),
    firstOverlapTime_(-1),
    split_(false),
    all_(),
    allIndex_(-1),
    writeVTK_(dict_.getOrDefault<bool>("writeVTK", true)),
    vtk_(),
    kernelSeconds_(0),
    reportSteps_(0),
    totalSeconds_(0),
    totalSteps_(0)
{
    Info<< "Particles (DEM) from " << dict_.objectPath() << nl;

    // How a parallel run holds the particles (checked in serial runs too:
    // the case's input, whatever the run). A coupled case holds them all
    // unless asked to split them
    word how;
    bool coupled = false;
    {
        const dictionary* modules =
            runTime.controlDict().findDict("modules");
        if (modules)
        {
            for (const entry& e : *modules)
            {
                coupled = coupled ||
                (
                    e.isDict()
                 && e.dict().getOrDefault<word>("type", e.keyword())
                 == "coupling"
                );
            }
        }
        how = dict_.getOrDefault<word>
        (
            "decomposition", coupled ? "replicated" : "split"
        );
        if (how != "split" && how != "replicated")
        {
            inputChecks::fatal
            (
                dict_, "decomposition",
                "Unknown decomposition '" + how + "'. Allowed: split (each"
                " process steps the particles of its block) or replicated"
                " (every process steps all particles)"
            );
        }
    }
    if (Pstream::parRun())
    {
        split_ = (how == "split");
        if (split_)
        {
            solver_.decompose(boxDecomposition::read(runTime));
            Info<< "    parallel run: the particles are split between the"
                << " processes with the box (decomposition split)" << nl;
            if (coupled)
            {
                // Ghosts for the coupling too: the spheres that reach this
                // block's cells, and lubrication's pairs (it checks)
                solver_.setGhostMargin
                (
                    inputChecks::getScalarOrDefault
                    (
                        dict_, "ghostMargin", 0.25, 0, 10, false,
                        "Ghosts kept this much further (in Dmax) for the"
                        " coupling"
                    )
                );
            }
        }
        else
        {
            Info<< "    parallel run: every process holds and steps all "
                << "particles (decomposition replicated)" << nl;
        }
    }

    restarted_ = readState();
    if (restarted_)
    {
        Info<< "    initial state: read " << statePath("state") << " (DEM step "
            << solver_.nSteps() << ")" << nl;
    }
    else
    {
        refuseOtherRunsStates("state");

        // The start-time input is the case's, also in a parallel run
        const fileName path
        (
            (
                Pstream::parRun()
              ? runTime_.globalPath()/runTime_.timeName()
              : runTime_.timePath()
            )/name/"initial"
        );
        const dictionary fileDict
        (
            dem::particleFile::read(path, solver_.cloud())
        );
        solver_.checkWalls(fileDict);
        solver_.initialise();
        Info<< "    initial state: " << path << nl;
    }

    speedLimitGiven_ = watchMaxSpeed_ > 0;
    scalar speed = solver_.maxSpeed();
    scalar overlap = solver_.maxOverlap();
    wallForceMean_ = solver_.wallForce();
    if (split_)
    {
        reduce(speed, maxOp<scalar>());
        reduce(overlap, maxOp<scalar>());
        Pstream::listCombineGather(wallForceMean_, plusEqOp<vector>());
        Pstream::listCombineScatter(wallForceMean_);
    }
    if (!speedLimitGiven_)
    {
        watchMaxSpeed_ = 100*max(solver_.domain().maxWallSpeed(), speed);
    }

    solver_.print(Info);
    Info<< "    watchdog: stops beyond overlap/D " << watchMaxOverlap_;
    if (watchMaxSpeed_ > 0)
    {
        Info<< " or a speed of " << watchMaxSpeed_ << " m/s";
    }
    Info<< ", or on a non-finite position" << nl;
    dtSub_ = solver_.deltaT();
    maxOverlapRun_ = overlap;

    Info<< "    overlaps beyond " << overlapWarning_
        << " D are reported (overlapWarning)" << nl;

    if (overlap > overlapWarning_)
    {
        WarningInFunction
            << "The initial particles overlap by up to "
            << overlap << " D (overlapWarning "
            << overlapWarning_ << ")" << endl;
    }

    // Into the case's VTK/: the master writes all particles, or, split,
    // each process its own as a piece and the master their summary
    if (writeVTK_ && (split_ || Pstream::master()))
    {
        vtk_.reset
        (
            new dem::particleVtkWriter
            (
                runTime.globalPath()/"VTK", name, runTime.value(), split_
            )
        );
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::demParticles::setDeltaT(const scalar deltaT)
{
    const scalar dt = solver_.deltaT();
    nSub_ = max(label(1), label(std::ceil(deltaT/dt*(1 - 1e-12))));
    dtSub_ = deltaT/nSub_;
    if (nSub_ > 1)
    {
        Info<< "    " << name() << ": host step " << deltaT
            << " s > DEM step " << dt << " s: " << nSub_
            << " sub-steps of " << dtSub_ << " s" << nl;
    }
}


bool Foam::demParticles::setSubCycles(const label n, const scalar deltaT)
{
    if (n < 1 || deltaT/n > 0.1*solver_.contactTime())
    {
        return false;
    }
    nSub_ = n;
    dtSub_ = deltaT/n;
    Info<< "    " << name() << ": " << nSub_ << " sub-steps of " << dtSub_
        << " s per host step (t_c/" << solver_.contactTime()/dtSub_ << ")"
        << nl;
    return true;
}


void Foam::demParticles::evolve()
{
    const auto t0 = std::chrono::steady_clock::now();

    forAll(wallForceMean_, wi)
    {
        wallForceMean_[wi] = Zero;
    }

    scalar stepMaxOverlap = 0;
    for (label s = 0; s < nSub_; ++s)
    {
        solver_.step(dtSub_);
        if (solver_.nonFinite())
        {
            stopAtLastGoodState("Watchdog: " + checkState());
        }
        forAll(wallForceMean_, wi)
        {
            wallForceMean_[wi] += solver_.wallForce()[wi];
        }
        stepMaxOverlap = max(stepMaxOverlap, solver_.maxOverlap());
    }
    forAll(wallForceMean_, wi)
    {
        wallForceMean_[wi] /= nSub_;
    }
    scalar speed = solver_.maxSpeed();
    if (split_)
    {
        // Each process's share of the wall forces; the watchdog's values
        // of all particles
        Pstream::listCombineGather(wallForceMean_, plusEqOp<vector>());
        Pstream::listCombineScatter(wallForceMean_);
        reduce(stepMaxOverlap, maxOp<scalar>());
        reduce(speed, maxOp<scalar>());
    }

    if
    (
        stepMaxOverlap > watchMaxOverlap_
     || (watchMaxSpeed_ > 0 && !(speed <= watchMaxSpeed_))
    )
    {
        stopAtLastGoodState("Watchdog: " + checkState(stepMaxOverlap));
    }

    maxOverlapInterval_ = max(maxOverlapInterval_, stepMaxOverlap);
    maxOverlapRun_ = max(maxOverlapRun_, stepMaxOverlap);
    if (stepMaxOverlap > overlapWarning_)
    {
        if (nOverlapSteps_ == 0)
        {
            firstOverlapTime_ = runTime_.value();
            WarningInFunction
                << "Overlap " << stepMaxOverlap << " D beyond overlapWarning "
                << overlapWarning_ << " at t = " << runTime_.value()
                << " s (DEM step " << solver_.nSteps() << ")." << nl
                << "    Stiffer contacts (kn) or lower speeds keep overlaps"
                << " small; later ones are counted in the progress lines"
                << endl;
        }
        ++nOverlapSteps_;
    }

    const scalar sec = std::chrono::duration<double>
    (
        std::chrono::steady_clock::now() - t0
    ).count();
    kernelSeconds_ += sec;
    reportSteps_ += nSub_;
    totalSeconds_ += sec;
    totalSteps_ += nSub_;
}


void Foam::demParticles::raiseSpeedLimit
(
    const scalar speed,
    const string& why
)
{
    if (speedLimitGiven_ || !(speed > watchMaxSpeed_))
    {
        return;
    }
    watchMaxSpeed_ = speed;
    Info<< "    " << name() << ": watchdog speed limit raised to "
        << watchMaxSpeed_ << " m/s (" << why.c_str() << ")" << nl;
}


Foam::string Foam::demParticles::checkState(const scalar overlap) const
{
    scalar v = solver_.maxSpeed();
    if (split_)
    {
        reduce(v, maxOp<scalar>());
    }
    OStringStream os;
    if (solver_.nonFinite() || !std::isfinite(v))
    {
        os  << "a particle position or velocity is not finite";
    }
    else if (overlap > watchMaxOverlap_)
    {
        os  << "particles overlap by " << overlap << " of the smaller"
            << " diameter, above watchdog/maxOverlap " << watchMaxOverlap_;
    }
    else if (watchMaxSpeed_ > 0 && v > watchMaxSpeed_)
    {
        os  << "a particle moves at " << v << " m/s, above watchdog/maxSpeed "
            << watchMaxSpeed_ << " m/s";
    }
    else
    {
        return string();
    }
    os  << " (particles, at DEM step " << solver_.nSteps() << ", t = "
        << runTime_.value() << " s)." << nl
        << "    Stiffer contacts (kn), a smaller DEM step (stepsPerContact)"
        << " or, coupled, a smaller lattice step (tau) keep particles from"
        << " running away";
    return os.str();
}


Foam::string Foam::demParticles::checkState() const
{
    scalar overlap = solver_.maxOverlap();
    if (split_)
    {
        reduce(overlap, maxOp<scalar>());
    }
    return checkState(overlap);
}


const Foam::dem::particleCloud& Foam::demParticles::allParticles() const
{
    if (!split_)
    {
        return solver_.cloud();
    }
    if (allIndex_ != runTime_.timeIndex())
    {
        solver_.gather(all_);
        allIndex_ = runTime_.timeIndex();
    }
    return all_;
}


void Foam::demParticles::report(Ostream& os) const
{
    const label n = solver_.nParticles();
    const scalar rate =
        kernelSeconds_ > 0 ? scalar(reportSteps_)*n/kernelSeconds_ : 0;
    label nPair = solver_.nPairContacts(), nWall = solver_.nWallContacts();
    scalar overlap = maxOverlapInterval_;
    if (split_)
    {
        reduce(nPair, sumOp<label>());
        reduce(nWall, sumOp<label>());
        reduce(overlap, maxOp<scalar>());
    }
    const scalar energy = solver_.kineticEnergy();

    os  << "particle-steps/s " << setprecision(4) << rate
        << ", contacts " << nPair << " + "
        << nWall << " wall, Z "
        << (n ? 2.0*nPair/n : 0)
        << ", max overlap/D " << overlap
        << ", kinetic energy " << energy << " J"
        << ", list builds " << solver_.neighbours().nBuilds()
        << setprecision(6);

    if (nOverlapSteps_)
    {
        os  << nl << "        overlap beyond " << overlapWarning_
            << " D in " << nOverlapSteps_ << " steps since t = "
            << firstOverlapTime_ << " s (largest " << maxOverlapRun_ << " D)";
    }
    forAll(wallForceMean_, wi)
    {
        os  << nl << "        wall " << solver_.domain().walls()[wi].name
            << " contact stress "
            << wallForceMean_[wi]/solver_.domain().wallArea(wi) << " Pa";
    }

    kernelSeconds_ = 0;
    reportSteps_ = 0;
    maxOverlapInterval_ = 0;
}


bool Foam::demParticles::readState()
{
    if (!isFile(statePath("state")))
    {
        return false;
    }

    readStateFile
    (
        "state",
        [&](Istream& is) { solver_.readParticles(is); },
        "Cannot read ", "Cannot read "
    );
    if (isFile(statePath("split")))
    {
        if (!split_)
        {
            FatalErrorInFunction
                << "The particle state " << statePath("state") << " is one"
                << " process's part of a run that split the particles"
                << " (decomposition split); this run "
                << (Pstream::parRun() ? "replicates them" : "is serial")
                << "." << nl << "    Continue it with mpirun -np N"
                << " lbmDemFoam -parallel and decomposition split, or join"
                << " the parts first: decomposeState -reconstruct"
                << exit(FatalError);
        }
        readStateFile
        (
            "split",
            [&](Istream& is) { solver_.readSplit(is); },
            "Cannot read the particles' split ",
            "Cannot read the particles' split "
        );
    }
    readStateFile
    (
        "contacts",
        [&](Istream& is) { solver_.readContacts(is); },
        "Cannot read the contact history ",
        "Cannot read the contact history "
    );
    wallForceMean_ = solver_.wallForce();
    if (split_)
    {
        Pstream::listCombineGather(wallForceMean_, plusEqOp<vector>());
        Pstream::listCombineScatter(wallForceMean_);
    }

    return true;
}


bool Foam::demParticles::writeState() const
{
    writeStateFile
    (
        "state", "demParticleState",
        [&](Ostream& os) { solver_.writeParticles(os); }
    );
    if (split_)
    {
        writeStateFile
        (
            "split", "demParticleSplit",
            [&](Ostream& os) { solver_.writeSplit(os); }
        );
    }
    writeStateFile
    (
        "contacts", "demContacts",
        [&](Ostream& os) { solver_.writeContacts(os); }
    );

    if (vtk_)
    {
        // (split: this process's own particles, a piece)
        const dem::particleCloud& c = solver_.cloud();
        const label n = solver_.nOwned();
        scalarField D(n), id(n);
        forAll(id, i)
        {
            D[i] = 2*c.radius[i];
            id[i] = c.id[i];
        }
        auto vec = [](const vectorField& f)
        {
            return reinterpret_cast<const double*>(f.cdata());
        };
        const std::vector<dem::particleVtkWriter::field> fields
        {
            {"diameter", 1, D.cdata()},
            {"velocity", 3, vec(c.v)},
            {"omega", 3, vec(c.omega)},
            {"force", 3, vec(c.f)},
            {"id", 1, id.cdata()}
        };
        if (split_)
        {
            vtk_->writePiece
            (
                runTime_.timeName(), runTime_.value(), n, vec(c.x), fields,
                Pstream::myProcNo(), Pstream::nProcs()
            );
        }
        else
        {
            vtk_->write
            (
                runTime_.timeName(), runTime_.value(), n, vec(c.x), fields
            );
        }
    }

    return true;
}


void Foam::demParticles::end()
{
    Info<< "Particles: " << totalSteps_ << " DEM steps";
    if (totalSeconds_ > 0)
    {
        Info<< ", " << scalar(totalSteps_)*solver_.nParticles()/totalSeconds_
            << " particle-steps/s (module time " << totalSeconds_ << " s)";
    }
    Info<< ", largest overlap " << maxOverlapRun_ << " D" << nl;
    if (nOverlapSteps_)
    {
        Info<< "    overlap beyond overlapWarning " << overlapWarning_
            << " D in " << nOverlapSteps_ << " steps" << nl;
    }
}


// ************************************************************************* //
