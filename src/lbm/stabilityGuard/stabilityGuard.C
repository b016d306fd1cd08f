/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "stabilityGuard.H"
#include "OStringStream.H"
#include "error.H"
#include "inputChecks.H"

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

using namespace Foam;

// The value of the user's key that gives time step dt
scalar valueForStep
(
    const lbm::latticeUnits& units,
    const scalar dt,
    const scalar Uref
)
{
    const lbm::latticeUnits u(units.dx(), dt, units.rho(), units.nu());
    if (units.stepKey() == "tau")
    {
        return u.tau();
    }
    if (units.stepKey() == "Ma")
    {
        return u.Ma(Uref);
    }
    return dt;
}


bool inside(const lbm::latticeUnits& u, const scalar Uref)
{
    return
        u.tau() > lbm::stabilityGuard::tauMin
     && (!(Uref > 0) || u.Ma(Uref) <= lbm::stabilityGuard::MaMax);
}

} // End anonymous namespace


// * * * * * * * * * * * * * Static Member Functions * * * * * * * * * * * * //

Foam::string Foam::lbm::stabilityGuard::diagnose
(
    const latticeUnits& units,
    const scalar Uref
)
{
    if (inside(units, Uref))
    {
        return string();
    }

    const word& key = units.stepKey();
    const scalar value = valueForStep(units, units.dt(), Uref);

    OStringStream os;

    const scalar tau = units.tau();
    if (!(tau > tauMin))
    {
        os  << key << " " << value << " gives tau = " << tau
            << ", at or below the stability limit tau > " << tauMin
            << " (nu = " << units.nu() << " m^2/s, dx = " << units.dx()
            << " m, deltaT = " << units.dt() << " s).";
    }
    else
    {
        os  << key << " " << value << " gives a lattice Mach number Ma = "
            << units.Ma(Uref) << " of the fastest boundary ("
            << Uref << " m/s), above the limit " << MaMax
            << " (compressibility error ~ Ma^2).";
    }

    // Candidate steps: tau = 1, Ma = 0.1, just above tauMin
    const scalar candidates[] =
    {
        units.deltaTForTau(1.0),
        Uref > 0 ? units.deltaTForMa(MaWarn, Uref) : units.deltaTForTau(1.0),
        1.05*units.deltaTForTau(tauMin)
    };

    for (const scalar dt : candidates)
    {
        const latticeUnits u(units.dx(), dt, units.rho(), units.nu());
        if (inside(u, Uref))
        {
            os  << nl << "    A value that works: " << key << " "
                << valueForStep(units, dt, Uref)
                << " (tau = " << u.tau();
            if (Uref > 0)
            {
                os  << ", Ma = " << u.Ma(Uref);
            }
            os  << ", deltaT = " << dt << " s)";
            return os.str();
        }
    }

    // No step satisfies both: the cell size must shrink
    const scalar dxMax =
        MaMax*Foam::sqrt(latticeUnits::cs2)*units.nu()
       /(Uref*latticeUnits::cs2*(tauMin - 0.5));

    // At dx = dxMax/4 and Ma = MaMax/2, tau - 1/2 = 2 (tauMin - 1/2)
    os  << nl << "    No time step satisfies both tau > " << tauMin
        << " and Ma <= " << MaMax << " at dx = " << units.dx() << " m."
        << nl << "    Refine the lattice: dx below " << dxMax
        << " m, e.g. dx " << 0.25*dxMax << " with Ma " << 0.5*MaMax
        << " (tau = " << 0.5 + 2*(tauMin - 0.5) << ")";

    return os.str();
}


void Foam::lbm::stabilityGuard::check
(
    const latticeUnits& units,
    const scalar Uref,
    const dictionary& dict
)
{
    const string reason = diagnose(units, Uref);

    if (!reason.empty())
    {
        inputChecks::fatal
        (
            dict,
            units.stepKey(),
            "Outside the stability envelope: " + reason
        );
    }

    if (Uref > 0 && units.Ma(Uref) > MaWarn)
    {
        WarningInFunction
            << "Lattice Mach number " << units.Ma(Uref) << " above "
            << MaWarn << ": compressibility error of order Ma^2 = "
            << sqr(units.Ma(Uref)) << nl << endl;
    }
}


// ************************************************************************* //
