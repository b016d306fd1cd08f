/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "lbmFluid.H"
#include "lbmStateHeader.H"
#include "stabilityGuard.H"
#include "inputChecks.H"
#include "addToRunTimeSelectionTable.H"
#include "IOmanip.H"
#include "Pstream.H"
#include <chrono>
#include <cmath>

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
    defineTypeNameAndDebug(lbmFluid, 0);
    addToRunTimeSelectionTable(solverModule, lbmFluid, dictionary);
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::scalar Foam::lbmFluid::referenceSpeed() const
{
    scalar U = domain_->maxWallSpeed();

    // Poiseuille centre-line speed a h^2/(8 nu) between the closest walls
    const label gap = domain_->minWallGap();
    if (gap > 0 && mag(acceleration_) > 0)
    {
        const scalar h = gap*units_->dx();
        U = max(U, mag(acceleration_)*h*h/(8*units_->nu()));
    }
    return U;
}


void Foam::lbmFluid::printSetup() const
{
    const lbm::latticeUnits& u = *units_;

    Info<< "Fluid (lattice Boltzmann) from " << dict_.objectPath() << nl
        << "    lattice " << solver_->lattice()
        << ", precision " << solver_->precision() << nl;
    collision_->print(Info, u.tau());
    domain_->print(Info, u.dx());
    u.print(Info);

    const scalar Uref = referenceSpeed();
    if (Uref > 0)
    {
        const label gap = domain_->minWallGap();
        const scalar Lref = (gap > 0 ? gap : domain_->n().z())*u.dx();
        Info<< "    U_ref = " << Uref << " m/s (fastest wall or body-force"
            << " Poiseuille estimate): lattice u = "
            << u.toLatticeVelocity(Uref) << ", Ma = " << u.Ma(Uref)
            << ", Re = U_ref L/nu = " << Uref*Lref/u.nu()
            << " (L = " << Lref << " m)" << nl;
    }
    if (mag(acceleration_) > 0)
    {
        Info<< "    body force " << acceleration_ << " m/s^2 = "
            << solver_->force() << " (lattice)" << nl;
    }
    Info<< "    populations: "
        << scalar(solver_->Q())*domain_->nCells()*solver_->bytesPerCell()
           /(2*solver_->Q())/1048576.0
        << " MiB per cell field, "
        << solver_->bytesPerCell()/2*domain_->nCells()/1048576.0
        << " MiB in all" << nl;
}


bool Foam::lbmFluid::stateIsGood
(
    labelVector& badCell,
    const scalar maxDeviation
) const
{
    badCell = solver_->findBadCell(1 - maxDeviation, 1 + maxDeviation);
    if (badCell.x() >= 0)
    {
        badCell += domain_->offset();
    }
    if (domain_->decomposition().decomposed())
    {
        // The first bad cell of the whole lattice, on every process
        const labelVector& n = domain_->n();
        scalar key =
            badCell.x() < 0
          ? VGREAT
          : badCell.x() + n.x()*(badCell.y() + scalar(n.y())*badCell.z());
        reduce(key, minOp<scalar>());
        if (key == VGREAT)
        {
            badCell = labelVector(-1, -1, -1);
        }
        else
        {
            const label k = label(key);
            badCell = labelVector
            (
                k % n.x(), (k/n.x()) % n.y(), k/(n.x()*n.y())
            );
        }
    }
    return badCell.x() < 0;
}


Foam::string Foam::lbmFluid::failure(const string& reason) const
{
    labelVector cell;
    stateIsGood(cell, maxDensityDeviation_);

    OStringStream os;
    os  << reason.c_str();
    if (cell.x() >= 0)
    {
        os  << " at cell " << cell << " (centre "
            << units_->dx()*(vector(cell) + vector::one*0.5) << " m)";
    }
    os  << " at step " << solver_->nSteps() << " (t = " << runTime_.value()
        << " s)." << nl
        << "    Density allowed: |rho/rho0 - 1| <= " << maxDensityDeviation_
        << " (watchdog/maxDensityDeviation)";
    if (transientSteps_ > 0)
    {
        os  << ", beyond it for up to " << transientSteps_ << " steps"
            << " (transientSteps) within " << hardDensityDeviation_
            << " (hardDensityDeviation) while the lattice Mach number stays"
            << " within " << transientMach_ << " (transientMach)";
    }
    os  << nl;
    if (driver().empty())
    {
        os  << "    Lower the Mach number (smaller deltaT or Ma), raise tau,"
            << " or use TRT with magic 0.25 (most stable)";
    }
    else
    {
        // Coupled: measured in dense sheared packings (doc/stability.md)
        os  << "    Lower the lattice step (smaller deltaT or Ma; at a given"
            << " dx that is a tau closer to 1/2): in frictional packings at"
            << " phi 0.57-0.60 the density at the spheres' contacts strayed"
            << " by up to 0.20-0.33 with the contact time 1.2 lattice steps,"
            << " by 0.13-0.18 with 5.8 (doc/stability.md)";
    }
    return os.str();
}


void Foam::lbmFluid::watchdogFail(const string& reason)
{
    stopAtLastGoodState("Watchdog: " + failure(reason));
}


Foam::string Foam::lbmFluid::checkState() const
{
    labelVector bad;
    if
    (
        stateIsGood
        (
            bad,
            transientSteps_ > 0 ? hardDensityDeviation_ : maxDensityDeviation_
        )
    )
    {
        return string();
    }
    return failure
    (
        "density excursion or non-finite density, found in the state to"
        " snapshot"
    );
}


bool Foam::lbmFluid::snapshotReady() const
{
    // Without tolerated excursions checkState has scanned at the limit
    if (transientSteps_ == 0)
    {
        return true;
    }
    labelVector bad;
    return excursionStart_ < 0 && stateIsGood(bad, maxDensityDeviation_);
}


void Foam::lbmFluid::watchExcursion
(
    const scalar rhoMin,
    const scalar rhoMax,
    const scalar Ma,
    const label step
)
{
    const scalar deviation = max(1 - rhoMin, rhoMax - 1);
    if (deviation > maxDensityDeviation_)
    {
        if (excursionStart_ < 0)
        {
            excursionStart_ = step;
            excursionPeak_ = 0;
        }
        excursionPeak_ = max(excursionPeak_, deviation);
        const label lasted = step - excursionStart_;
        if
        (
            transientSteps_ == 0
         || deviation > hardDensityDeviation_
         || Ma > transientMach_
        )
        {
            OStringStream os;
            os  << "density excursion, rho/rho0 in [" << rhoMin << ", "
                << rhoMax << "]";
            if (transientSteps_ > 0 && deviation > hardDensityDeviation_)
            {
                os  << ", beyond hardDensityDeviation";
            }
            else if (transientSteps_ > 0)
            {
                os  << ", with the fluid accelerated to lattice Mach " << Ma
                    << " (beyond transientMach " << transientMach_
                    << "): a runaway, not a contact's excursion";
            }
            watchdogFail(os.str());
        }
        if (lasted >= transientSteps_)
        {
            OStringStream os;
            os  << "density excursion beyond " << maxDensityDeviation_
                << " for " << lasted << " steps (from step "
                << excursionStart_ << ", peak " << excursionPeak_ << ")";
            watchdogFail(os.str());
        }
    }
    else if (excursionStart_ >= 0)
    {
        const label lasted = step - excursionStart_;
        ++nTransients_;
        largestTransient_ = max(largestTransient_, excursionPeak_);
        longestTransient_ = max(longestTransient_, lasted);
        Info<< "Watchdog: a density excursion to |rho/rho0 - 1| = "
            << excursionPeak_ << " from step " << excursionStart_
            << " fell back below " << maxDensityDeviation_ << " within "
            << lasted << " steps (tolerated: transientSteps "
            << transientSteps_ << ")" << nl;
        excursionStart_ = -1;
    }
}


void Foam::lbmFluid::end()
{
    if (transientSteps_ > 0)
    {
        Info<< "Watchdog: " << nTransients_ << " tolerated density"
            << " excursion(s) beyond " << maxDensityDeviation_;
        if (nTransients_)
        {
            Info<< ", the largest " << largestTransient_ << ", the longest "
                << longestTransient_ << " steps";
        }
        if (excursionStart_ >= 0)
        {
            Info<< "; one under way at the end (from step "
                << excursionStart_ << ", peak " << excursionPeak_ << ")";
        }
        Info<< nl;
    }
}


void Foam::lbmFluid::initialiseCouette()
{
    // The gap: the direction with walls on both faces
    label dir = -1;
    for (label d = 0; d < 3; ++d)
    {
        if (domain_->faceWall(2*d) >= 0 && domain_->faceWall(2*d + 1) >= 0)
        {
            dir = d;
        }
    }
    if (dir < 0)
    {
        inputChecks::fatal
        (
            dict_, "initialFlow",
            "initialFlow couette needs walls on both faces of one direction"
        );
    }

    // Linear between the two walls, which sit half a cell outside
    const vector U0 = domain_->walls()[domain_->faceWall(2*dir)].U;
    const vector U1 = domain_->walls()[domain_->faceWall(2*dir + 1)].U;
    const labelVector& n = domain_->n();
    const labelVector& ln = domain_->localN();
    const label o = domain_->offset()[dir];
    vectorField u(domain_->nLocalCells());
    label c = 0;
    for (label z = 0; z < ln.z(); ++z)
    {
        for (label y = 0; y < ln.y(); ++y)
        {
            for (label x = 0; x < ln.x(); ++x)
            {
                const label k = o + (dir == 0 ? x : dir == 1 ? y : z);
                const scalar s = (k + 0.5)/n[dir];
                u[c++] = units_->toLatticeVelocity((1 - s)*U0 + s*U1);
            }
        }
    }
    solver_->initialise(scalarField(u.size(), 1), u);

    Info<< "    initial state: rest density, linear (Couette) velocity from "
        << U0 << " to " << U1 << " m/s across "
        << boxDomain::directionNames[dir] << nl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::lbmFluid::lbmFluid
(
    const word& name,
    Time& runTime,
    const dictionary& moduleDict
)
:
    solverModule(name, runTime, moduleDict),
    acceleration_(dict_.getOrDefault<vector>("acceleration", Zero)),
    maxDensityDeviation_(0.2),
    transientSteps_(0),
    hardDensityDeviation_(0.3),
    transientMach_(0.1),
    snapshotInterval_(1000),
    checkInterval_(10),
    excursionStart_(-1),
    excursionPeak_(0),
    nTransients_(0),
    largestTransient_(0),
    longestTransient_(0),
    writeVTK_(dict_.getOrDefault<bool>("writeVTK", true)),
    kernelSeconds_(0),
    reportSteps_(0)
{
    const scalar dx = inputChecks::getPositive
    (
        dict_, "dx", "The lattice cell size (m)"
    );

    domain_.reset
    (
        new lbm::latticeDomain
        (
            boxDomain::read(runTime, &dict_), dx,
            boxDecomposition::read(runTime)
        )
    );
    units_.reset(new lbm::latticeUnits(dict_, domain_->maxWallSpeed()));

    lbm::stabilityGuard::check(*units_, referenceSpeed(), dict_);

    collision_ = lbm::collisionModel::New(dict_);

    const dictionary& watch = dict_.subOrEmptyDict("watchdog");
    maxDensityDeviation_ = inputChecks::getScalarOrDefault
    (
        watch, "maxDensityDeviation", 0.2, 0, 1, true
    );
    transientSteps_ = inputChecks::getLabelOrDefault
    (
        watch, "transientSteps", 0, 0, labelMax
    );
    hardDensityDeviation_ = inputChecks::getScalarOrDefault
    (
        watch, "hardDensityDeviation", max(0.3, maxDensityDeviation_),
        maxDensityDeviation_, 1
    );
    transientMach_ = inputChecks::getScalarOrDefault
    (
        watch, "transientMach", 0.1, 0, 1, true
    );
    snapshotInterval_ = inputChecks::getLabelOrDefault
    (
        watch, "snapshotInterval", 1000, 0, labelMax
    );
    checkInterval_ = inputChecks::getLabelOrDefault
    (
        watch, "checkInterval", 10, 1, labelMax
    );

    List<vector> wallU(domain_->walls().size());
    forAll(wallU, wi)
    {
        wallU[wi] = units_->toLatticeVelocity(domain_->walls()[wi].U);
    }

    solver_ = lbm::lbmSolver::New
    (
        inputChecks::getChoice
        (
            dict_, "lattice", lbm::lbmSolver::lattices(), "D3Q15"
        ),
        inputChecks::getChoice
        (
            dict_, "precision", lbm::lbmSolver::precisions(), "double"
        ),
        *domain_,
        wallU,
        collision_->rates(units_->tau()),
        units_->toLatticeAcceleration(acceleration_),
        dict_
    );

    solver_->setStatsInterval(checkInterval_);

    // Measured (doc/stability.md, the stability map): Couette flow's wall
    // stress is off by 2 % (TRT 3/16, Ma 0.1) to 10 % (TRT 1/4, Ma 0.3) in
    // single precision at tau 0.506, exact to 1e-5 from tau 0.55
    if (solver_->precision() == "single" && units_->tau() < 0.55)
    {
        WarningInFunction
            << "tau " << units_->tau() << " in single precision: at tau"
            << " 0.506 the wall stress of Couette flow was off by 2-10 %"
            << " (doc/stability.md); use precision double, or tau >= 0.55"
            << endl;
    }

    printSetup();

    if (!readState())
    {
        refuseOtherRunsStates("state");

        const word flow = inputChecks::getChoice
        (
            dict_, "initialFlow", {"uniform", "couette"}, "uniform"
        );
        if (flow == "couette")
        {
            initialiseCouette();
        }
        else
        {
            const vector U0(dict_.getOrDefault<vector>("initialU", Zero));
            solver_->initialise(1, units_->toLatticeVelocity(U0));
            Info<< "    initial state: rest density, U = " << U0 << " m/s"
                << nl;
        }
    }
    else
    {
        Info<< "    initial state: read " << statePath("state") << " (step "
            << solver_->nSteps() << ")" << nl;
    }

    labelVector bad;
    if (!stateIsGood(bad, maxDensityDeviation_))
    {
        FatalIOErrorInFunction(dict_)
            << "The initial state has a non-positive, non-finite or"
            << " out-of-range density at cell " << bad
            << " (allowed |rho/rho0 - 1| <= " << maxDensityDeviation_
            << ")" << exit(FatalIOError);
    }

    if (writeVTK_)
    {
        // One VTK/ for the case: a parallel run's pieces go into the root
        vtk_.reset
        (
            new lbm::latticeVtkWriter
            (
                runTime.globalPath()/"VTK", name, runTime.value(),
                domain_->decomposition().decomposed()
            )
        );
    }

}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::vector Foam::lbmFluid::wallForce(const label wallI) const
{
    return units_->toSIForce(solver_->wallForces()[wallI]);
}


Foam::scalar Foam::lbmFluid::wallArea(const label wallI) const
{
    const label dir = domain_->walls()[wallI].face/2;
    const labelVector& n = domain_->n();
    return scalar(n[(dir + 1) % 3])*n[(dir + 2) % 3]*sqr(units_->dx());
}


void Foam::lbmFluid::fields(scalarField& rho, vectorField& U) const
{
    solver_->moments(rho, U);
    rho *= units_->rho();
    U *= units_->dx()/units_->dt();
}


Foam::scalar Foam::lbmFluid::deltaT() const
{
    return units_->dt();
}


void Foam::lbmFluid::evolve()
{
    const auto t0 = std::chrono::steady_clock::now();
    solver_->step();
    kernelSeconds_ += std::chrono::duration<double>
    (
        std::chrono::steady_clock::now() - t0
    ).count();
    ++reportSteps_;

    const lbm::kernelStats& s = solver_->stats();
    const bool measured = (s.step == solver_->nSteps() - 1);

    if (measured && !std::isfinite(s.mass))
    {
        watchdogFail("non-finite populations (NaN or Inf)");
    }
    if (measured)
    {
        watchExcursion
        (
            s.rhoMin, s.rhoMax,
            std::sqrt(s.u2Max/lbm::latticeUnits::cs2), s.step
        );
    }
}


void Foam::lbmFluid::report(Ostream& os) const
{
    const lbm::kernelStats& s = solver_->stats();
    const scalar mlups =
        kernelSeconds_ > 0
      ? reportSteps_*domain_->nCells()/kernelSeconds_/1e6
      : 0;

    os  << "MLUPS " << setprecision(4) << mlups
        << ", rho/rho0 [" << setprecision(8) << s.rhoMin << ", "
        << s.rhoMax << "]"
        << ", Ma max " << setprecision(3)
        << std::sqrt(s.u2Max/lbm::latticeUnits::cs2)
        << ", mass drift " << s.mass/domain_->nCells() - 1
        << setprecision(6);

    if (domain_->decomposition().decomposed() && reportSteps_ > 0)
    {
        // Process 0's share of its step (the others' are alike)
        double halo, wait, reduce;
        solver_->exchangeSeconds(halo, wait, reduce);
        os  << nl << "        parallel: halo exchange " << setprecision(3)
            << 1e3*halo/reportSteps_ << " ms/step (waiting "
            << 1e3*wait/reportSteps_ << "), reductions "
            << 1e3*reduce/reportSteps_ << " ms/step, of "
            << 1e3*kernelSeconds_/reportSteps_ << " ms/step"
            << setprecision(6);
    }

    forAll(domain_->walls(), wi)
    {
        os  << nl << "        wall " << domain_->walls()[wi].name
            << " stress " << wallForce(wi)/wallArea(wi) << " Pa";
    }

    kernelSeconds_ = 0;
    reportSteps_ = 0;
}


bool Foam::lbmFluid::readState()
{
    if (!isFile(statePath("state")))
    {
        return false;
    }

    readStateFile("state", [&](Istream& is) { solver_->read(is); });
    return true;
}


bool Foam::lbmFluid::writeState() const
{
    writeStateFile
    (
        "state", lbm::lbmStateHeader::fileClass(),
        [&](Ostream& os) { solver_->write(os); }
    );

    if (vtk_)
    {
        scalarField rho;
        vectorField U;
        fields(rho, U);

        const std::vector<lbm::latticeVtkWriter::field> vtkFields
        {
            {"rho", 1, rho.cdata()},
            {"U", 3, reinterpret_cast<const double*>(U.cdata())}
        };
        const boxDecomposition& dec = domain_->decomposition();
        if (dec.decomposed())
        {
            std::vector<std::array<int, 6>> blocks(dec.nBlocks());
            for (label r = 0; r < dec.nBlocks(); ++r)
            {
                labelVector o, ln;
                dec.cells(domain_->n(), o, ln, r);
                blocks[r] =
                    {int(o.x()), int(o.y()), int(o.z()),
                     int(ln.x()), int(ln.y()), int(ln.z())};
            }
            const std::array<int, 6>& b = blocks[dec.rank()];
            vtk_->writePiece
            (
                runTime_.timeName(), runTime_.value(), b.data() + 3,
                b.data(), units_->dx(), vtkFields, dec.rank(), blocks
            );
        }
        else
        {
            const labelVector& n = domain_->n();
            const int cells[3] = {int(n.x()), int(n.y()), int(n.z())};
            vtk_->write
            (
                runTime_.timeName(), runTime_.value(), cells, units_->dx(),
                vtkFields
            );
        }
    }

    return true;
}


// ************************************************************************* //
