/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::lbm::latticeUnits

Description
    Conversion between SI and lattice units. The lattice unit system has
    cell size dx = 1, time step dt = 1 and reference density rho = 1, so
    that a velocity converts with dx/dt, a stress with rho (dx/dt)^2 and a
    force with rho dx^4/dt^2. The kinematic viscosity is
        nu = c_s^2 (tau - 1/2) dx^2/dt,  c_s^2 = 1/3.

    From a dictionary: the cell size dx, the density rho, the viscosity
    (nu, or the dynamic viscosity mu) and exactly one of
        tau     relaxation time (lattice units)
        Ma      lattice Mach number U_ref dt/(dx c_s) of the fastest
                boundary (needs U_ref > 0)
        deltaT  time step (s)
    which fixes the time step.

Usage
    \verbatim
    dx      2e-5;       // m
    rho     1165;       // kg/m^3
    nu      1.768e-5;   // m^2/s (or mu, Pa s)
    tau     0.8;        // or Ma 0.05; or deltaT 1e-6;
    \endverbatim

SourceFiles
    latticeUnits.C

\*---------------------------------------------------------------------------*/

#ifndef latticeUnits_H
#define latticeUnits_H

#include "dictionary.H"
#include "vector.H"

namespace Foam
{
namespace lbm
{

/*---------------------------------------------------------------------------*\
                         Class latticeUnits Declaration
\*---------------------------------------------------------------------------*/

class latticeUnits
{
public:

    //- Speed of sound squared (lattice units)
    static constexpr scalar cs2 = 1.0/3.0;


private:

    // Private Data

        //- Cell size (m)
        scalar dx_;

        //- Time step (s)
        scalar dt_;

        //- Density (kg/m^3)
        scalar rho_;

        //- Kinematic viscosity (m^2/s)
        scalar nu_;

        //- The key that fixed the time step (tau, Ma or deltaT)
        word stepKey_;


public:

    // Constructors

        //- Construct from the four defining values
        latticeUnits
        (
            const scalar dx,
            const scalar dt,
            const scalar rho,
            const scalar nu,
            const word& stepKey = "deltaT"
        );

        //- Construct from a dictionary; Uref is the fastest boundary
        //  speed (m/s), used only if the dictionary gives Ma
        latticeUnits(const dictionary& dict, const scalar Uref);


    // Member Functions

        // Defining values

            scalar dx() const { return dx_; }
            scalar dt() const { return dt_; }
            scalar rho() const { return rho_; }
            scalar nu() const { return nu_; }
            const word& stepKey() const { return stepKey_; }


        // Derived lattice values

            //- Relaxation time
            scalar tau() const;

            //- Lattice viscosity c_s^2 (tau - 1/2)
            scalar nuLattice() const;

            //- Lattice Mach number of a speed (m/s)
            scalar Ma(const scalar U) const;


        // Conversions (SI -> lattice and back)

            scalar toLatticeVelocity(const scalar U) const;
            vector toLatticeVelocity(const vector& U) const;
            scalar toSIVelocity(const scalar u) const;
            vector toSIVelocity(const vector& u) const;

            //- Acceleration (m/s^2) to lattice force density (rho = 1)
            vector toLatticeAcceleration(const vector& a) const;

            //- Lattice stress (force per lattice area) to Pa
            scalar toSIStress(const scalar s) const;
            vector toSIStress(const vector& s) const;

            //- Lattice force to N
            vector toSIForce(const vector& f) const;

            //- The force unit rho dx^4/dt^2 (N)
            scalar forceUnit() const;

            //- Lattice density to kg/m^3
            scalar toSIDensity(const scalar rhoLattice) const;

            //- Time step to time step needed for a relaxation time
            scalar deltaTForTau(const scalar tau) const;

            //- Time step for a lattice Mach number of speed U (m/s)
            scalar deltaTForMa(const scalar Ma, const scalar U) const;


        //- Print the unit system and lattice values
        void print(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace lbm
} // End namespace Foam

#endif

// ************************************************************************* //
