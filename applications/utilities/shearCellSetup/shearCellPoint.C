/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "shearCellPoint.H"
#include "inputChecks.H"
#include "mathematicalConstants.H"
#include "OStringStream.H"
#include "IOmanip.H"
#include "Switch.H"
#include <cmath>

using Foam::constant::mathematical::pi;

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::shearCellPoint::read(const dictionary& dict)
{
    Dmax = inputChecks::getPositive(dict, "Dmax", "Largest particle diameter D_p (m)");
    alpha = inputChecks::getScalarOrDefault
    (
        dict, "alpha", 0.8, 0, 1, true,
        "Smallest over largest diameter: D uniform in [alpha Dmax, Dmax]"
    );
    rho = inputChecks::getPositive(dict, "rho", "Fluid and particle density (kg/m^3)");
    mu = inputChecks::getPositive(dict, "mu", "Fluid viscosity eta_f (Pa s)");
    phi = inputChecks::getScalar(dict, "phi", 0, 0.7405, true, "Solid fraction");
    seed = inputChecks::getLabelOrDefault(dict, "seed", 1, 0, labelMax);

    if (!dict.isDict("contact"))
    {
        inputChecks::fatal
        (
            dict, "contact",
            "Missing sub-dictionary 'contact', e.g. contact { kn 1000;"
            " Dref 7.1e-5; knExponent 1; restitution 0.7; mu 0.5; }"
        );
    }
    const dictionary& cd = dict.subDict("contact");
    knRef = inputChecks::getPositive(cd, "kn", "Normal contact stiffness (N/m) at Dref");
    Dref = inputChecks::getScalarOrDefault
    (
        cd, "Dref", Dmax, 0, GREAT, true,
        "Diameter (m) at which kn is given (default Dmax)"
    );
    knExponent = inputChecks::getScalarOrDefault
    (
        cd, "knExponent", 1, -10, 10, false,
        "kn scales as (Dmax/Dref)^knExponent (1: overlap/D kept at a stress)"
    );
    restitution = inputChecks::getScalar(cd, "restitution", 0, 1, true);
    muP = inputChecks::getScalarOrDefault(cd, "mu", 0.5, 0, GREAT, false, "Friction coefficient mu_p");
    // Default 4: with plates as soft as the spheres, phi 0.58 at the base
    // group fails at strain 0.28 (a sphere pressed on a plate penetrates
    // the first fluid cells); with 4 it runs to strain 1.5
    wallKnFactor = inputChecks::getScalarOrDefault
    (
        cd, "wallKnFactor", 4, 0, GREAT, true,
        "Stiffness of the plates' contacts over kn (rigid plates: a sphere"
        " pressed on them penetrates the first fluid cells less)"
    );

    // The plates' grip. Smooth frictional plates (the default: their
    // contacts as the spheres') let a dense packing slide on them as a
    // block: at phi 0.58-0.60 the middle of the gap shears at under 1 %
    // of the plates' rate and mu_e is 0.09-0.18. Friction 10 with rolling
    // resistance 0.5 on the plates' contacts grips the first layer, the
    // gap shears and mu_e is 0.36 (doc/study.md, "The plates' grip")
    wallMu = inputChecks::getScalarOrDefault
    (
        cd, "wallMu", muP, 0, GREAT, false,
        "Friction coefficient of the plates' contacts (default mu)"
    );
    wallRollingFriction = inputChecks::getScalarOrDefault
    (
        cd, "wallRollingFriction", 0, 0, GREAT, false,
        "Rolling resistance mu_r of the plates' contacts (default 0)"
    );

    gammaDot = inputChecks::getPositive(dict, "gammaDot", "Shear rate (1/s)");
    box = inputChecks::get<vector>(dict, "box", "Box lengths (Lx Ly Lz) in Dmax");
    cellsPerDiameter = inputChecks::getScalar
    (
        dict, "cellsPerDiameter", 4, 64, false,
        "Lattice cells per Dmax (at least 4: the drag of partially"
        " saturated cells falls quickly below)"
    );
    endStrain = inputChecks::getPositive(dict, "endStrain", "Strain gammadot t at the end");
    // Measured (doc/study.md, Allrun-steady): at phi 0.3 eta_r is steady
    // from strain 1; at phi 0.5 its mean over strain 1-2 is 30 % above
    // that over 2-8
    averageFrom = inputChecks::getScalarOrDefault
    (
        dict, "averageFrom", min(phi < 0.5 ? 1.0 : 2.0, 0.5*endStrain),
        0, endStrain, false,
        "Strain from which the results are averaged (default 1 below"
        " phi 0.5, 2 from it)"
    );

    const dictionary& sd = dict.subOrEmptyDict("steadyState");
    steadyWindow = inputChecks::getScalarOrDefault
    (
        sd, "window", 0, 0, GREAT, false,
        "Strain window of the steady-state test (0: run to endStrain)"
    );
    steadyTolerance = inputChecks::getScalarOrDefault
    (
        sd, "tolerance", 0.02, 0, 1, true,
        "Relative change of the window mean of eta_r accepted as steady"
    );

    const dictionary& ld = dict.subOrEmptyDict("lattice");
    // The stability map (doc/stability.md): at phi 0.55 the shear cell
    // was unstable at Ma 0.1 (tau 0.8, and BGK at every tau), stable at
    // Ma 0.03 up to tau 0.8 (frictional packings from phi 0.56 also need
    // their contacts resolved: jammedContactSteps)
    MaMax = inputChecks::getScalarOrDefault
    (
        ld, "MaMax", phi >= densePhi ? 0.03 : 0.1, 0, 0.3, true,
        "Largest lattice Mach number of the plates (default 0.1, 0.03"
        " from phi 0.5)"
    );
    contactSteps = inputChecks::getScalarOrDefault
    (
        ld, "contactSteps", defaultContactSteps(), 0, 1000, false,
        "Smallest contact time t_c in lattice steps (default 5.8 from phi"
        " 0.56 with friction, from 0.55 with mu_p above 0.5 or plates that"
        " grip, 10 from 0.59 with plates that grip, 0: none)"
    );
    tauMin = inputChecks::getScalarOrDefault(ld, "tauMin", 0.55, 0.505, 1.5);
    tauMax = inputChecks::getScalarOrDefault(ld, "tauMax", 1.0, tauMin, 1.5);

    writeVTK = dict.getOrDefault<bool>("writeVTK", true);
    stabilityCheck = dict.getOrDefault<bool>("stabilityCheck", true);

    const dictionary& simDict = dict.subOrEmptyDict("similarity");
    // Measured (doc/study.md): the mapping keeps eta_r at phi 0.3 and,
    // within its noise, at 0.55; from 0.56, with the contact-time step,
    // within the scatter between packings (about 25 %), but there it
    // needs tau close to 1/2 (tauMin 0.506): dense points are mapped
    // only when asked
    similarityPhiMax = inputChecks::getScalarOrDefault
    (
        simDict, "phiMax", 0.55, 0, 1, true,
        "Densest solid fraction mapped (denser points run directly)"
    );
    ReSim = inputChecks::getScalarOrDefault
    (
        simDict, "Re", 0, 0, GREAT, false,
        "Particle Reynolds number simulated when Re_p is below it"
        " (0: off)"
    );
}


void Foam::shearCellPoint::chooseLattice(const dictionary& dict)
{
    dx = Dmax/cellsPerDiameter;
    for (direction d = 0; d < 3; ++d)
    {
        const scalar n = box[d]*cellsPerDiameter;
        cells[d] = label(n + 0.5);
        if (cells[d] < 1 || mag(n - cells[d]) > 1e-6*n)
        {
            OStringStream os;
            os  << "box " << box << " x cellsPerDiameter "
                << cellsPerDiameter << " is not a whole number of cells"
                << " along " << "xyz"[d] << " (" << n << ")";
            inputChecks::fatal(dict, "box", os.str());
        }
    }

    U = 0.5*gammaDot*H();

    const dictionary& ld = dict.subOrEmptyDict("lattice");
    const entry* tauEntry = ld.findEntry("tau", keyType::LITERAL);
    const bool chosen =
        !tauEntry
     || (
            tauEntry->isStream() && tauEntry->stream().size()
         && tauEntry->stream()[0].isWord()
         && tauEntry->stream()[0].wordToken() == "auto"
        );
    if (!chosen)
    {
        tau = inputChecks::getScalar(ld, "tau", tauMin, tauMax);
    }
    else
    {
        // The largest step that keeps the plates within MaMax; dense
        // points at most denseTauMax
        const scalar nu = muSim/rho;
        const scalar tauMa = 0.5 + std::sqrt(3.0)*MaMax*nu/(U*dx);
        tau = min(tauMax, tauMa);
        const scalar tauC = tauForContacts();
        if (tauC < min(tau, denseTauMax))
        {
            tau = tauC;
            tauNote =
                "t_c = " + Foam::name(contactSteps) + " lattice steps, from"
                " phi "
              + Foam::name(gripJammed() ? gripJammedPhi : jammedPhiOf())
              + " with friction"
              + (muP > highFriction ? " mu_p > " + Foam::name(highFriction) : "")
              + (platesGrip() ? " and plates that grip" : "");
        }
        if (phi >= densePhi && tau > denseTauMax)
        {
            tau = max(tauMin, denseTauMax);
            tauNote =
                "dense: at most " + Foam::name(denseTauMax) + " from phi "
              + Foam::name(densePhi);
        }
        if (softJammed() && tau > softTauMax)
        {
            tau = max(tauMin, softTauMax);
            tauNote =
                "soft contacts, kappa in [" + Foam::name(softKappaMin) + ", "
              + Foam::name(softKappa) + "): at most "
              + Foam::name(softTauMax) + " from phi " + Foam::name(jammedPhiOf())
              + " with friction";
        }
        // (suggested only where it is not already the setting)
        const std::string lowerTauMin
        (
            tauMin > 0.506
          ? ", or lattice { tauMin 0.506; } (TRT was measured accurate and"
            " stable down to tau 0.506)"
          : ""
        );
        if (tau < tauMin && tauC < tauMa)
        {
            OStringStream os;
            os  << "No relaxation time in [tauMin, tauMax] = [" << tauMin
                << ", " << tauMax << "] gives a lattice step of t_c/"
                << contactSteps << " (contactSteps; t_c = " << contactTime
                << " s, the stiffest contact): tau " << tauC << " would,"
                << " below the stable and accurate range." << nl
                << "    Dense frictional packings need their contacts"
                << " resolved in time (doc/stability.md): use"
                << " cellsPerDiameter "
                << ceil(cellsPerDiameter*sqrt((tauMin - 0.5)/(tauC - 0.5)))
                << " or more (tau - 1/2 ~ n^2), or a higher mu"
                << lowerTauMin.c_str();
            inputChecks::fatal(dict, "phi", os.str());
        }
        if (tau < tauMin)
        {
            OStringStream os;
            os  << "No relaxation time in [tauMin, tauMax] = [" << tauMin
                << ", " << tauMax << "] keeps the plates' lattice Mach"
                << " number within MaMax " << MaMax << ": it is "
                << MachAt(tauMin) << " at tauMin (tau " << tauMa
                << " would give MaMax, below the stable and accurate"
                << " range)." << nl
                << "    The lattice Mach number is (tau - 1/2) Re_p"
                << " box_z/(2 sqrt(3) n) for n cells per diameter: use"
                << " cellsPerDiameter "
                << ceil(cellsPerDiameter*MachAt(tauMin)/MaMax)
                << " or more (Ma ~ 1/n), a lower gammaDot, or a higher mu"
                << lowerTauMin.c_str();
            inputChecks::fatal(dict, "gammaDot", os.str());
        }
    }

    Ma = MachAt(tau);
    if (Ma > MaMax*(1 + 1e-9))
    {
        OStringStream os;
        os  << "tau " << tau << " gives the plates a lattice Mach number "
            << Ma << ", above MaMax " << MaMax << "." << nl
            << "    Remove lattice/tau to let the set-up choose, or lower"
            << " it to " << 0.5 + (tau - 0.5)*MaMax/Ma;
        inputChecks::fatal(ld, "tau", os.str());
    }
    const scalar tauC = tauForContacts();
    if (tau > tauC*(1 + 1e-9))
    {
        OStringStream os;
        os  << "tau " << tau << " gives a lattice step of t_c/"
            << contactTime/((tau - 0.5)*dx*dx/(3*muSim/rho))
            << ", longer than t_c/" << contactSteps << " (contactSteps; t_c = "
            << contactTime << " s, the stiffest contact)." << nl
            << "    Measured (base group, 6 D_p box): frictional packings"
            << " at phi 0.57-0.60 with t_c 1.2 lattice steps (tau 0.8)"
            << " stray from the fluid's density by up to 0.20-0.33 at the"
            << " spheres' contacts, at 100, 330 and 1056 1/s, where the"
            << " watchdog stops runs (0.2); with 5.8 by 0.13-0.18"
            << " (doc/stability.md)." << nl;
        if (gripJammed())
        {
            os  << "    With plates that grip, phi 0.59 at 100 1/s and 0.60"
                << " at 1056 1/s were stopped with t_c in 5.8 lattice steps"
                << " (the density at a contact, an overlap of 0.2 D) and ran"
                << " with 10." << nl;
        }
        refuseTau(ld, os.str(), tauC);
    }
    if (softJammed() && tau > softTauMax*(1 + 1e-9))
    {
        OStringStream os;
        os  << "tau " << tau << " with soft contacts (kappa " << kappa
            << " in [" << softKappaMin << ", " << softKappa << ")) at phi "
            << phi << " with friction."
            << nl << "    Measured at phi 0.60 (6 D_p box): kappa 6.8e4 at tau"
            << " 0.595-0.69 was stopped at strain 1.35-1.66 by the fluid's"
            << " density at the plates (beyond 0.3), with t_c resolved in"
            << " 5.8 or 10 lattice steps; at tau 0.55 and 0.53 it ran"
            << " (doc/stability.md)." << nl;
        refuseTau(ld, os.str(), softTauMax);
    }
    dt = (tau - 0.5)*dx*dx/(3*muSim/rho);
    stepsPerStrain = 1/(gammaDot*dt);
}


void Foam::shearCellPoint::refuseTau
(
    const dictionary& latticeDict,
    const std::string& why,
    const scalar tauThatWorks
) const
{
    if (!stabilityCheck)
    {
        WarningInFunction
            << why.c_str() << "    Run as asked (stabilityCheck off)" << endl;
        return;
    }
    OStringStream os;
    os  << why.c_str() << "    Remove lattice/tau to let the set-up choose,"
        << " or lower it to " << tauThatWorks;
    inputChecks::fatal(latticeDict, "tau", os.str());
}


void Foam::shearCellPoint::refuse
(
    const dictionary& dict,
    const word& key,
    const std::string& why
) const
{
    if (!stabilityCheck)
    {
        WarningInFunction
            << why.c_str() << nl
            << "    Run as asked (stabilityCheck off)" << endl;
        return;
    }
    inputChecks::fatal(dict, key, why);
}


void Foam::shearCellPoint::checkStability(const dictionary& dict) const
{
    if (phi >= 0.5 && !platesGrip())
    {
        WarningInFunction
            << "smooth plates at phi " << phi << ": measured at the base"
            << " group (6 D_p box, 1056 1/s), the middle half of the gap"
            << " sheared at 0.22 of the plates' rate at phi 0.5, 0.15 at"
            << " 0.56 and under 0.03 from 0.58, the packing sliding on a"
            << " plate as a block; tau/gammaDot is then not the"
            << " suspension's viscosity (doc/study.md, \"The plates'"
            << " grip\"). Plates that grip: contact { wallMu 10;"
            << " wallRollingFriction 0.5; }; the function object"
            << " bulkShearRate (the results' shearRatio) measures how much"
            << " of the gap shears" << endl;
    }
    const scalar cellRe = ReSimulated()/cellsPerDiameter;
    if (cellRe > maxCellReynolds)
    {
        OStringStream os;
        os  << "Re_p/n = " << cellRe << " (Re_p " << ReSimulated()
            << (s < 1 ? " simulated, " : " run directly, ")
            << cellsPerDiameter << " cells per D_p) is above "
            << maxCellReynolds << ": the flow about the particles is not"
            << " resolved on the lattice." << nl
            << "    Measured (D_p 8.931 mm in 2.06 Pa s, phi 0.1-0.46, 8-12"
            << " cells per D_p, 6 D_p box): at phi 0.1 the block error of"
            << " eta_r is 0.3-0.4 % up to Re_p/n 2.7 and 2-4 % at 3.0-3.4;"
            << " from 3.6 eta_r comes out wrong (negative at phi 0.1) or"
            << " the fluid runs away, with the plates' lattice Mach number"
            << " 0.1 and 0.05 alike (doc/stability.md)." << nl
            << "    Use cellsPerDiameter "
            << label(std::ceil(cellsPerDiameter*cellRe/maxCellReynolds))
            << " or more, a lower gammaDot, or a higher mu";
        refuse(dict, "gammaDot", os.str());
    }
    if (muP == 0)
    {
        return;
    }
    if (phi >= inertialJammedPhi && ReSimulated() > maxJammedReynolds)
    {
        OStringStream os;
        os  << "phi " << phi << " with friction at Re_p " << ReSimulated()
            << (s < 1 ? " (simulated)" : " (run directly)") << ", above "
            << maxJammedReynolds << ": near jamming the spheres' inertia"
            << " runs away." << nl
            << "    Measured (D_p 8.931 mm in 2.06 Pa s, 6 D_p box, plates"
            << " that grip, k_n 0.25-4 times the study's, 1-3 packings):"
            << " phi 0.59-0.60 ran at Re_p 4.5 and 7.4 (19 of 24 points, 8"
            << " of 8 at 7.4) and were stopped at 9.9 (7 of 8) and 14.9 (12"
            << " of 12, with 10 cells per D_p too), by an overlap of 0.2 D"
            << " or the fluid's density, at every stiffness"
            << " (doc/stability.md, \"Inertia and soft contacts near"
            << " jamming\")." << nl
            << "    Use ";
        if (s < 1)
        {
            os  << "similarity { Re " << maxJammedReynolds << "; } or lower";
        }
        else
        {
            os  << "gammaDot <= " << gammaDot*maxJammedReynolds/Rep;
        }
        os  << ", phi below " << inertialJammedPhi
            << ", or 'stabilityCheck off;' to run it anyway";
        refuse(dict, "gammaDot", os.str());
    }
    else if (phi >= inertialJammedPhi && collisionNumber() > softCollisions)
    {
        WarningInFunction
            << "phi " << phi << " with soft contacts for the rate: "
            << collisionName() << " = " << collisionNumber() << " is above "
            << softCollisions << ". Measured (D_p 8.931 mm in 2.06 Pa s,"
            << " Re_p 4.5-7.4): phi 0.59-0.60 ran up to 0.0134, and 3 of 4"
            << " points at 0.0162 were stopped by an overlap of 0.2 D"
            << " (doc/stability.md). Stiffer contacts (contact/kn) keep the"
            << " collisions' overlaps smaller" << endl;
    }
    if
    (
        phi >= edgePhi && kappa >= softKappaMin && kappa < softKappa
    )
    {
        WarningInFunction
            << "phi " << phi << " with friction and kappa " << kappa
            << ": measured at phi 0.60 in an 8 D_p box to strain 4 (tau"
            << " 0.55), kappa 6.8e4 ran in 2 of 3 points and was stopped"
            << " in the third by an overlap of 0.2 D at strain 3.3"
            << " (eta_r/kappa 0.015 where it ran, the largest overlaps"
            << " 0.16-0.20 D); kappa " << edgeKappa << " ran in 3 of 3"
            << " (doc/stability.md). A setting that works: contact/kn "
            << knRef*edgeKappa/kappa << " (kappa " << edgeKappa << ")"
            << endl;
    }
    if (phi >= inertialJammedPhi && kappa < softKappaMin)
    {
        WarningInFunction
            << "phi " << phi << " with friction and soft contacts: kappa "
            << kappa << " is below " << softKappaMin << ". Near jamming the"
            << " largest overlap follows the stress over the stiffness,"
            << " eta_r/kappa, not the rate. Measured at phi 0.59-0.60 (D_p"
            << " 0.893 mm in 2.06 Pa s): in an 8 D_p box kappa 6.5e3 was"
            << " stopped by an overlap of 0.2 D (2 of 2, tau 0.72), 2.1e4"
            << " ran (2 of 2), and from 6.8e4 all 6 ran; in a 6 D_p box"
            << " kappa 6.5e3 ran at tau 0.8 and was stopped at 0.55, and"
            << " 2.1e4 was stopped at both (doc/stability.md). Stiffer"
            << " contacts (contact/kn) or a lower gammaDot raise kappa"
            << endl;
    }
    if (stabilityCheck && phi > 0.565 && wallKnFactor < 4)
    {
        OStringStream os;
        os  << "phi " << phi << " with friction and plates only "
            << wallKnFactor << " times as stiff as the spheres: measured at"
            << " phi 0.58 (base group, 8 D_p box, tau 0.8), plates as soft"
            << " as the spheres stopped the run at strain 0.26-0.28 (with and"
            << " without lubrication), 4 times stiffer ran to strain 1.5;"
            << " at phi 0.60 the density next to a plate as soft as the"
            << " spheres ran away (to 0.4 rho0 within 300 steps)"
            << " (doc/stability.md)." << nl
            << "    Use contact { wallKnFactor 4; } (the default), or"
            << " 'stabilityCheck off;' to run it anyway";
        inputChecks::fatal(dict.subDict("contact"), "wallKnFactor", os.str());
    }
    if (phi <= maxMeasuredPhi)
    {
        return;
    }
    if (!stabilityCheck)
    {
        WarningInFunction
            << "phi " << phi << " with friction is denser than "
            << maxMeasuredPhi << ", the densest measured (doc/stability.md);"
            << " the watchdogs stop the run and keep it restartable if it"
            << " fails" << endl;
        return;
    }
    OStringStream os;
    os  << "phi " << phi << " with friction (mu_p " << muP << ") is above "
        << maxMeasuredPhi << ", the densest solid fraction measured." << nl
        << "    Measured at the base group (D_p 0.071 mm, eta_f 0.0206 Pa s,"
        << " 6 D_p box, 8 cells per D_p): phi 0.60 runs to strain 3 with"
        << " and without lubrication with the contact time 5.8 lattice"
        << " steps (tau 0.56); random packings of these spheres jam near"
        << " phi 0.64." << nl
        << "    Use phi <= " << maxMeasuredPhi << ", or 'stabilityCheck off;'"
        << " to run it anyway (the watchdogs then stop it if it fails and"
        << " write the last good state)";
    inputChecks::fatal(dict, "phi", os.str());
}


Foam::scalar Foam::shearCellPoint::stiffestContactTime() const
{
    // A pair of the smallest spheres, or one of them on a plate
    const scalar m = rho*pi/6*pow3(alpha*Dmax);
    const scalar l = std::log(restitution);
    const scalar zeta = -l/std::sqrt(sqr(pi) + l*l);
    const scalar omega2 = max(2*knSim/m, wallKnFactor*knSim/m);
    return pi/std::sqrt(omega2*(1 - zeta*zeta));
}


Foam::scalar Foam::shearCellPoint::tauForContacts() const
{
    if (contactSteps <= 0)
    {
        return GREAT;
    }
    return 0.5 + 3*(muSim/rho)*(contactTime/contactSteps)/(dx*dx);
}


void Foam::shearCellPoint::demSteps()
{
    subSteps = max(label(1), label(std::ceil(dt/(contactTime/50)*(1 - 1e-12))));
    demStep = dt/subSteps;
}


Foam::scalar Foam::shearCellPoint::MachAt(const scalar t) const
{
    const scalar step = (t - 0.5)*dx*dx/(3*muSim/rho);
    return std::sqrt(3.0)*U*step/dx;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::shearCellPoint::shearCellPoint(const dictionary& dict)
{
    read(dict);

    kn = knRef*std::pow(Dmax/Dref, knExponent);
    Rep = rho*gammaDot*sqr(Dmax)/mu;
    kappa = kn/(mu*gammaDot*Dmax);

    s = (ReSim > 0 && Rep < ReSim && phi <= similarityPhiMax) ? Rep/ReSim : 1;
    muSim = s*mu;
    knSim = s*kn;

    checkStability(dict);
    contactTime = stiffestContactTime();
    chooseLattice(dict);
    demSteps();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::shearCellPoint::writeValues(Ostream& os) const
{
    const vector Lm(L());
    os.precision(12);

    os  << "// The physical point" << nl;
    os.writeEntry("Dmax", Dmax);
    os.writeEntry("alpha", alpha);
    os.writeEntry("phi", phi);
    os.writeEntry("seed", seed);
    os.writeEntry("rho", rho);
    os.writeEntry("muPhysical", mu);
    os.writeEntry("knPhysical", kn);
    os.writeEntry("restitution", restitution);
    os.writeEntry("muP", muP);
    os.writeEntry("gammaDot", gammaDot);

    os  << nl << "// As simulated (mu and kn lowered by s with the similarity)"
        << nl;
    os.writeEntry("similarityFactor", s);
    os.writeEntry("stressScale", 1/s);
    os.writeEntry("mu", muSim);
    os.writeEntry("kn", knSim);
    os.writeEntry("knWall", wallKnFactor*knSim);
    os.writeEntry("muWall", wallMu);
    os.writeEntry("rollingFrictionWall", wallRollingFriction);
    os.writeEntry("dx", dx);
    os.writeEntry("tau", tau);
    os.writeEntry("L", Lm);
    os.writeEntry("Ubottom", vector(-U, 0, 0));
    os.writeEntry("Utop", vector(U, 0, 0));

    os  << nl << "// The run (s)" << nl;
    os.writeEntry("writeVTK", Switch(writeVTK));
    os.writeEntry("endTime", endTime());
    os.writeEntry("writeInterval", endTime()/4);
    os.writeEntry("averageFrom", averageFrom/gammaDot);
    os.writeEntry("sampleInterval", sampleInterval());
    os.writeEntry("steadyWindow", steadyWindow/gammaDot);
    os.writeEntry("steadyTolerance", steadyTolerance);

    os  << nl << "// Dimensionless groups and cost" << nl;
    os.writeEntry("Re_p", Rep);
    os.writeEntry("Re_sim", ReSimulated());
    os.writeEntry("kappa", kappa);
    os.writeEntry("Ma", Ma);
    os.writeEntry("cellsPerDiameter", cellsPerDiameter);
    os.writeEntry("nCells", scalar(cells[0])*cells[1]*cells[2]);
    os.writeEntry("stepsPerStrain", stepsPerStrain);
    os.writeEntry("steps", label(std::ceil(endStrain*stepsPerStrain)));
    os.writeEntry("subSteps", subSteps);
}


void Foam::shearCellPoint::print(Ostream& os) const
{
    os  << "Shear-cell point" << nl
        << "    D_p = " << Dmax << " m (D in [" << alpha*Dmax << ", "
        << Dmax << "]), phi " << phi << ", seed " << seed << nl
        << "    eta_f = " << mu << " Pa s, rho = " << rho
        << " kg/m^3, gammadot = " << gammaDot << " 1/s" << nl
        << "    k_n = " << kn << " N/m ("
        << knRef << " (D_p/" << Dref << ")^" << knExponent
        << "), e = " << restitution << ", mu_p = " << muP << nl
        << "    plates: k_n x " << wallKnFactor << ", friction " << wallMu
        << ", rolling resistance " << wallRollingFriction << nl
        << "    box " << box << " D_p = " << L() << " m, plates at +-"
        << U << " m/s" << nl
        << "Dimensionless groups" << nl
        << "    Re_p = rho gammadot D_p^2/eta_f = " << Rep
        << " (= the Stokes number, neutrally buoyant)" << nl
        << "    kappa = k_n/(eta_f gammadot D_p) = " << kappa << nl
        << "    " << collisionName() << " = " << collisionNumber()
        << " (the collisions' overlap over D: the largest is about 0.3, 1"
        << " and 4 times it at phi 0.1, 0.3 and 0.5)" << nl
        << "    the viscous number I_v = eta_f gammadot/P is measured"
        << " (suspensionStress)" << nl;
    if (s < 1)
    {
        os  << "Stokes-limit similarity (Re_p " << Rep << " < Re_sim "
            << ReSim << "): eta_f and k_n lowered by s = " << s
            << " (simulated " << muSim << " Pa s, " << knSim
            << " N/m), kappa kept, stresses mapped back by 1/s = "
            << 1/s << nl;
    }
    else if (ReSim > 0 && phi > similarityPhiMax && Rep < ReSim)
    {
        os  << "Stokes-limit similarity not applied: phi " << phi
            << " is above its phiMax " << similarityPhiMax
            << " (run directly at Re_p " << Rep << ")" << nl;
    }
    else if (ReSim > 0)
    {
        os  << "Stokes-limit similarity not needed: Re_p " << Rep
            << " >= Re_sim " << ReSim << nl;
    }
    os  << "Lattice" << nl
        << "    dx = D_p/" << cellsPerDiameter << " = " << dx << " m, "
        << cells[0] << " x " << cells[1] << " x " << cells[2]
        << " cells" << nl
        << "    tau = " << tau << " (in [" << tauMin << ", " << tauMax
        << "], plates' lattice Mach " << Ma << " <= " << MaMax
        << (tauNote.empty() ? "" : "; ") << tauNote.c_str() << ")" << nl
        << "    dt = " << dt << " s, " << stepsPerStrain
        << " lattice steps per unit strain" << nl
        << "DEM" << nl
        << "    t_c = " << contactTime << " s (the stiffest contact), "
        << subSteps << " sub-steps of " << demStep << " s = t_c/"
        << contactTime/demStep << " per lattice step" << nl
        << "Run" << nl
        << "    strain " << endStrain << " (averages from " << averageFrom
        << "): " << label(std::ceil(endStrain*stepsPerStrain))
        << " lattice steps, end time " << endTime() << " s; clusters,"
        << " bulk shear and coordination every " << sampleInterval()
        << " steps" << nl;
    if (steadyWindow > 0)
    {
        os  << "    stops early once the mean eta_r of the last "
            << steadyWindow << " strain changes by less than "
            << steadyTolerance << " from the window before" << nl;
    }
}


// ************************************************************************* //
