/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::dem::particleCloud

Description
    Structure-of-arrays storage of solid spheres: one contiguous array per
    quantity (positions, velocities, angular velocities, forces, torques,
    radii, masses and inverse masses and moments of inertia), which the hot
    loops read through raw pointers.

    The order of the particles changes when the neighbour list sorts them
    (for memory locality); id() is the permanent identity (the index in the
    initial particle file).

    externalForce() and externalTorque() are added to the contact forces at
    every step and held over sub-steps: the hook through which a coupling
    module applies hydrodynamic forces. They are permuted with the
    particles.

SourceFiles
    particleCloud.C

\*---------------------------------------------------------------------------*/

#ifndef particleCloud_H
#define particleCloud_H

#include "vectorField.H"
#include "scalarField.H"
#include "labelList.H"

namespace Foam
{
namespace dem
{

/*---------------------------------------------------------------------------*\
                        Class particleCloud Declaration
\*---------------------------------------------------------------------------*/

class particleCloud
{
public:

    // Public Data (SoA; kernels take the raw arrays)

        //- Permanent particle identity
        labelList id;

        //- Radius (m)
        scalarField radius;

        //- Mass (kg), inverse mass, inverse moment of inertia (solid sphere)
        scalarField mass;
        scalarField invMass;
        scalarField invInertia;

        //- The inverses the integration uses: of the mass and moment of
        //  inertia plus any added by a coupling for a host step (the fluid
        //  it moves with the particle); equal to invMass and invInertia
        //  otherwise
        scalarField invMassKick;
        scalarField invInertiaKick;

        //- Position (m), velocity (m/s), angular velocity (1/s)
        vectorField x;
        vectorField v;
        vectorField omega;

        //- Force (N) and torque (N m) of the last force evaluation
        vectorField f;
        vectorField torque;

        //- External force and torque (coupling hook), held over sub-steps
        vectorField fExt;
        vectorField torqueExt;

        //- Values another module keeps with each particle (a coupling's
        //  slaved fluid): resized, reordered and sent between processes
        //  with the particle, not written with its state
        List<scalarField> carriedScalars;
        List<vectorField> carriedVectors;


    // Constructors

        particleCloud() = default;


    // Member Functions

        label size() const { return radius.size(); }

        //- Carry n more scalars (vectors) with each particle, zero until
        //  set; returns the index of the first in carriedScalars
        //  (carriedVectors)
        label carryScalars(const label n);
        label carryVectors(const label n);

        //- Resize every array (new entries zero)
        void setSize(const label n);

        //- Set the masses and inertias of solid spheres of density rho
        void setMasses(const scalar rho);

        //- Reorder: new particle i is old particle order[i] (a shorter
        //  order keeps those particles only)
        void reorder(const labelUList& order);

        //- Append the particles of another cloud
        void append(const particleCloud& other);

        //- Every per-particle array, in one fixed order (for the exchange
        //  of particles between processes)
        template<class Action>
        void forEachArray(Action act)
        {
            act(id); act(radius); act(mass); act(invMass); act(invInertia);
            act(invMassKick); act(invInertiaKick); act(x); act(v);
            act(omega); act(f); act(torque); act(fExt); act(torqueExt);
            for (scalarField& a : carriedScalars) { act(a); }
            for (vectorField& a : carriedVectors) { act(a); }
        }
        template<class Action>
        void forEachArray(Action act) const
        {
            const_cast<particleCloud&>(*this).forEachArray
            (
                [&](const auto& a) { act(a); }
            );
        }

        //- Translational and rotational kinetic energy (J)
        scalar kineticEnergy() const;
};


} // End namespace dem
} // End namespace Foam

#endif

// ************************************************************************* //
