/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "latticeUnits.H"
#include "IOmanip.H"
#include "inputChecks.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::lbm::latticeUnits::latticeUnits
(
    const scalar dx,
    const scalar dt,
    const scalar rho,
    const scalar nu,
    const word& stepKey
)
:
    dx_(dx),
    dt_(dt),
    rho_(rho),
    nu_(nu),
    stepKey_(stepKey)
{}


Foam::lbm::latticeUnits::latticeUnits
(
    const dictionary& dict,
    const scalar Uref
)
:
    dx_(inputChecks::getPositive(dict, "dx", "The lattice cell size (m)")),
    dt_(0),
    rho_
    (
        inputChecks::getPositive
        (
            dict, "rho", "The fluid density (kg/m^3) must be positive"
        )
    ),
    nu_(0),
    stepKey_()
{
    // Viscosity: kinematic nu or dynamic mu
    const bool hasNu = dict.found("nu", keyType::LITERAL);
    const bool hasMu = dict.found("mu", keyType::LITERAL);

    if (hasNu == hasMu)
    {
        inputChecks::fatal
        (
            dict, hasNu ? "nu" : "mu",
            "Give exactly one of 'nu' (kinematic viscosity, m^2/s) and"
            " 'mu' (dynamic viscosity, Pa s)"
        );
    }

    nu_ =
        hasNu
      ? inputChecks::getPositive(dict, "nu")
      : inputChecks::getPositive(dict, "mu")/rho_;

    // The time step: exactly one of tau, Ma, deltaT
    const wordList keys({"tau", "Ma", "deltaT"});
    label nFound = 0;
    for (const word& key : keys)
    {
        if (dict.found(key, keyType::LITERAL))
        {
            ++nFound;
            stepKey_ = key;
        }
    }

    if (nFound != 1)
    {
        inputChecks::fatal
        (
            dict, stepKey_,
            "Give exactly one of 'tau' (relaxation time), 'Ma' (lattice"
            " Mach number of the fastest boundary) and 'deltaT' (time"
            " step, s) to fix the time step; found "
          + std::to_string(nFound)
        );
    }

    if (stepKey_ == "tau")
    {
        const scalar tau = dict.get<scalar>("tau");
        dt_ = deltaTForTau(tau);
    }
    else if (stepKey_ == "Ma")
    {
        const scalar Ma = inputChecks::getPositive(dict, "Ma");
        if (!(Uref > 0))
        {
            inputChecks::fatal
            (
                dict, "Ma",
                "Ma fixes the time step from the fastest boundary speed,"
                " but no boundary moves.\n    Give tau (e.g. tau 0.8;) or"
                " deltaT instead"
            );
        }
        dt_ = deltaTForMa(Ma, Uref);
    }
    else
    {
        dt_ = inputChecks::getPositive(dict, "deltaT", "The time step (s)");
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalar Foam::lbm::latticeUnits::tau() const
{
    return 0.5 + nuLattice()/cs2;
}


Foam::scalar Foam::lbm::latticeUnits::nuLattice() const
{
    return nu_*dt_/(dx_*dx_);
}


Foam::scalar Foam::lbm::latticeUnits::Ma(const scalar U) const
{
    return toLatticeVelocity(U)/Foam::sqrt(cs2);
}


Foam::scalar Foam::lbm::latticeUnits::toLatticeVelocity(const scalar U) const
{
    return U*dt_/dx_;
}


Foam::vector Foam::lbm::latticeUnits::toLatticeVelocity(const vector& U) const
{
    return U*(dt_/dx_);
}


Foam::scalar Foam::lbm::latticeUnits::toSIVelocity(const scalar u) const
{
    return u*dx_/dt_;
}


Foam::vector Foam::lbm::latticeUnits::toSIVelocity(const vector& u) const
{
    return u*(dx_/dt_);
}


Foam::vector
Foam::lbm::latticeUnits::toLatticeAcceleration(const vector& a) const
{
    return a*(dt_*dt_/dx_);
}


Foam::scalar Foam::lbm::latticeUnits::toSIStress(const scalar s) const
{
    return s*rho_*sqr(dx_/dt_);
}


Foam::vector Foam::lbm::latticeUnits::toSIStress(const vector& s) const
{
    return s*(rho_*sqr(dx_/dt_));
}


Foam::vector Foam::lbm::latticeUnits::toSIForce(const vector& f) const
{
    return f*(rho_*sqr(dx_*dx_/dt_));
}


Foam::scalar Foam::lbm::latticeUnits::forceUnit() const
{
    return rho_*sqr(dx_*dx_/dt_);
}


Foam::scalar Foam::lbm::latticeUnits::toSIDensity(const scalar r) const
{
    return r*rho_;
}


Foam::scalar Foam::lbm::latticeUnits::deltaTForTau(const scalar tau) const
{
    return cs2*(tau - 0.5)*dx_*dx_/nu_;
}


Foam::scalar Foam::lbm::latticeUnits::deltaTForMa
(
    const scalar Ma,
    const scalar U
) const
{
    return Ma*Foam::sqrt(cs2)*dx_/U;
}


void Foam::lbm::latticeUnits::print(Ostream& os) const
{
    os  << "    dx    = " << dx_ << " m" << nl
        << "    dt    = " << dt_ << " s  (from " << stepKey_ << ")" << nl
        << "    rho   = " << rho_ << " kg/m^3" << nl
        << "    nu    = " << nu_ << " m^2/s  (mu = " << nu_*rho_
        << " Pa s)" << nl
        << "    tau   = " << setprecision(10) << tau() << setprecision(6)
        << "  (lattice nu = " << nuLattice() << ")" << nl;
}


// ************************************************************************* //
