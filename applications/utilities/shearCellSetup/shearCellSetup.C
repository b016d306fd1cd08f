/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later (links OpenFOAM)
-------------------------------------------------------------------------------
Application
    shearCellSetup

Group
    grpPreProcessingUtilities

Description
    Derives one point of the shear-cell study from its physical parameters
    (system/shearCellDict, see shearCellPoint): chooses the lattice
    (cell size, relaxation time within the stable and accurate range), the
    Stokes-limit similarity if asked for, the run's end and averaging
    times, and writes them to constant/shearCellValues, which the case's
    dictionaries include:
    \verbatim
    point { #include "shearCellValues" }     // in constant/; from system/:
                                            // "../constant/shearCellValues"
    dx      $:point.dx;
    \endverbatim
    Prints the dimensionless groups, the lattice, the DEM sub-steps and the
    cost. A point that no lattice can run within the limits is refused,
    with what would make it possible.

Usage
    \b shearCellSetup [-dict <file>]

    system/shearCellDict:
    \verbatim
    Dmax            7.1e-5;     // m, D_p
    alpha           0.8;        // D uniform in [alpha Dmax, Dmax]
    rho             1165;       // kg/m^3, fluid and particles
    mu              0.0206;     // Pa s, eta_f
    phi             0.3;
    seed            1;
    contact
    {
        kn          1000;       // N/m at Dref
        Dref        7.1e-5;     // m (default Dmax)
        knExponent  1;          // kn ~ (Dmax/Dref)^knExponent
        restitution 0.7;
        mu          0.5;        // mu_p
        wallKnFactor 4;         // the plates' stiffness over kn (default 4)
        wallMu      0.5;        // the plates' contact friction (default mu)
        wallRollingFriction 0;  // and rolling resistance (default 0); with
                                // 10 and 0.5 the plates grip a dense
                                // packing instead of letting it slide
    }
    gammaDot        1056;       // 1/s
    box             (8 8 8);    // in Dmax; plates on z, periodic x, y
    cellsPerDiameter 8;
    endStrain       3;
    averageFrom     1;          // strain (default 1 below phi 0.5, 2 from
                                // it: Allrun-steady of viscosityScaling)
    steadyState     { window 1; tolerance 0.02; }   // optional early stop
    lattice         { MaMax 0.1; tauMin 0.55; tauMax 1; }  // or { tau 0.8; }
                                // (MaMax default 0.1, 0.03 from phi 0.5)
                                // contactSteps 5.8: a lattice step of at
                                // most t_c/5.8 (default from phi 0.56
                                // with friction, 0.55 with mu_p above
                                // 0.5 or plates that grip, 10 from 0.59
                                // with plates that grip, else 0: none)
                                // (tau auto: chosen, the default)
    similarity      { Re 0.3; phiMax 0.55; }  // optional: Stokes-limit
                                // similarity, up to phiMax (default 0.55)
    writeVTK        yes;        // VTK output of the fluid and particles
    stabilityCheck  yes;        // refuse beyond the measured limits below
                                // (off: warn and run as asked)
    \endverbatim

    Measured limits (the base group; doc/stability.md): from phi 0.56
    frictional points take a lattice step of at most t_c/5.8, from 0.55
    with mu_p above 0.5 (mu_p 1.0 at phi 0.55 was stopped by the density
    at the contacts at tau 0.8 at 100-1056 1/s, phi 0.54 ran) (with the
    contact time t_c 1.2 lattice steps, phi 0.57-0.60 stray from the
    fluid's density by up to 0.20-0.33 at the spheres' contacts, at 100,
    330 and 1056 1/s; with 5.8 by 0.13-0.18); with plates that grip
    from phi 0.55 (from 0.54 with mu_p above 0.5 too: mu_p 1.0 at 0.54
    was stopped at tau 0.8 at 33-330 1/s), and t_c/10 from 0.59 (with
    5.8, phi 0.59 at 100 1/s was
    stopped by the density at a contact and 0.60 at 1056 1/s by an
    overlap of 0.2 D; with 10 both ran to strain 3); denser than
    phi 0.60 (the densest measured) is refused unless stabilityCheck is
    off; from phi 0.5 the chosen tau is at most 0.8, and from phi 0.56
    with friction and soft contacts (kappa 3.5e4-1.5e5) at most 0.55 (at
    phi 0.60, kappa 6.8e4, tau 0.595-0.69 was stopped by the density at
    the plates, 0.55 ran), a larger one given refused; the plates are 4
    times stiffer than the spheres by default (as soft as the spheres,
    phi 0.58 fails at strain 0.28). Run directly at D_p 8.931 mm in 2.06
    Pa s: frictional points from phi 0.59 above Re_p 8.5 are refused (at
    9.9 and 14.9 they stopped at every contact stiffness, at 4.5 and 7.4
    19 of 24 ran), and from 0.59 a collision number sqrt(Re_p/kappa)
    above 0.015 is warned of (3 of 4 stopped at 0.0162, by an overlap of
    0.2 D), and so is a stiffness number kappa below 3.5e4 (at kappa 6.5e3
    phi 0.59-0.60 was stopped by an overlap of 0.2 D in an 8 D_p box, 2 of
    2), and from phi 0.595 a kappa in [3.5e4, 1.5e5) (at phi 0.60 kappa
    6.8e4 ran in 2 of 3 points in an 8 D_p box, one stopped by an overlap
    of 0.2 D at strain 3.3; 2.1e5 ran in 3 of 3).

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "IOdictionary.H"
#include "OFstream.H"
#include "shearCellPoint.H"

using namespace Foam;

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Derive a shear-cell point from its physical parameters:"
        " writes constant/shearCellValues"
    );
    argList::noParallel();
    argList::addOption("dict", "file", "Alternative to system/shearCellDict");

    #include "setRootCase.H"

    // Not the case's controlDict: it includes the values written here
    dictionary controlDict;
    controlDict.add("deltaT", 1);
    controlDict.add("writeFrequency", 1);
    Time runTime
    (
        controlDict, args.rootPath(), args.caseName(), "system", "constant",
        false, false
    );

    const fileName dictPath
    (
        args.getOrDefault<fileName>("dict", runTime.system()/"shearCellDict")
    );
    IOdictionary dict
    (
        IOobject
        (
            dictPath.name(),
            dictPath.isAbsolute() ? dictPath.path() : fileName(dictPath.path()),
            runTime,
            IOobject::MUST_READ,
            IOobject::NO_WRITE
        )
    );

    const shearCellPoint point(dict);
    point.print(Info);

    const fileName out(runTime.path()/runTime.constant()/"shearCellValues");
    {
        OFstream os(out);
        IOobject io("shearCellValues", runTime.constant(), runTime);
        io.writeHeader(os, "dictionary");
        os  << "// Written by shearCellSetup from " << dict.objectPath()
            << ": do not edit, edit that file and rerun" << nl << nl;
        point.writeValues(os);
        IOobject::writeEndDivider(os);
    }
    Info<< "Written " << out << nl << nl << "End" << nl << endl;

    return 0;
}


// ************************************************************************* //
