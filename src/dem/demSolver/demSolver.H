/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::dem::demSolver

Description
    The discrete-element physics without any case or Time: box and walls,
    contact model, particles, neighbour list, forces and the
    velocity-Verlet step. The module demParticles wraps it with the case
    I/O; tests and benchmarks drive it directly.

    Integration (velocity Verlet, second order; as LAMMPS nve/sphere):
    \verbatim
        v += dt/2 (F + F_ext)/m,  omega += dt/2 (T + T_ext)/I,  x += dt v
        rebuild the list if some particle moved more than skin/2
        F, T = contacts(x, v, omega) + m g                (history += v_t dt)
        v += dt/2 (F + F_ext)/m,  omega += dt/2 (T + T_ext)/I
    \endverbatim
    The contact forces see the velocities of the half step. The external
    force and torque (the coupling hook) enter both half kicks with their
    current value: a force held over a step (or over the sub-steps of a
    host step) gives exactly the impulse F_ext dt, which keeps the momentum
    exchange with the fluid exact. The stored force f (and the VTK 'force')
    is contacts plus gravity, without the external part. The time step
    comes from the contact time t_c of the stiffest contact: the shortest
    over the pairs of the lightest and the heaviest particles and of these
    with each wall.

    A step is one parallel region (none for one thread) in named steps:
    kickDrift (first half kick, drift, wrap, displacement since the build),
    listExpired (the rebuild decision), the build if due, initForces
    (gravity), the contact model's threadForces and applySpills, and kick
    (the second half kick, the same code as the first).

    Decomposed (decompose(), a parallel run's boxDecomposition): the
    particles are split between the processes by particleExchange. The
    cloud then holds this process's own particles first (nOwned()) and
    ghost copies of other processes' particles after them; only the own
    ones are integrated. A step then runs as: kickDrift of the own
    particles; the rebuild decision over all processes (one reduction);
    at a build, migration, sort and new ghosts (rebuildDecomposed),
    otherwise the ghosts' positions and velocities refreshed; forces and
    the second kick. The wall forces and the contact statistics are this
    process's share; the time step and the list's skin are those of all
    particles.

SourceFiles
    demSolver.C

\*---------------------------------------------------------------------------*/

#ifndef demSolver_H
#define demSolver_H

#include "boxDomain.H"
#include "particleCloud.H"
#include "neighbourList.H"
#include "contactModel.H"
#include "extraForces.H"
#include "particleExchange.H"
#include "labelPair.H"
#include "DynamicList.H"
#include "autoPtr.H"

namespace Foam
{
namespace dem
{

/*---------------------------------------------------------------------------*\
                          Class demSolver Declaration
\*---------------------------------------------------------------------------*/

class demSolver
{
    // Private Data

        //- The particle dictionary (parameters)
        const dictionary& dict_;

        scalar rho_;
        autoPtr<boxDomain> domain_;
        autoPtr<contactModel> model_;
        vector gravity_;
        particleCloud cloud_;
        autoPtr<neighbourList> list_;

        //- Skin in units of Dmax, builds between sorts
        scalar skinD_;
        label sortInterval_;

        //- Contact time of the stiffest contact, its kind, the time step
        scalar tc_;
        word stiffest_;
        scalar dt_;

        //- DEM steps since the start of the simulation
        label nSteps_;

        //- Tangential displacement of each wall since the start (m)
        List<vector> wallDisplacement_;

        // Wall arrays for the kernel
        labelList wallAxis_;
        scalarList wallPos_;
        scalarList wallSign_;
        List<vector> wallU_;

        //- Force of the particles on each wall, last step (N)
        List<vector> wallForce_;

        //- External forces or torques may be non-zero (off: not read)
        bool external_;

        // Statistics of the last force evaluation
        label nPairContacts_;
        label nWallContacts_;
        scalar maxOverlap_;

        //- A position became non-finite: the step stopped there
        bool nonFinite_;

        //- Forces another module adds at every step (not owned), or null
        extraForces* extra_;

        //- A decomposed state was read (readSplit): the contacts read next
        //  are this process's list
        bool splitRead_;

        //- A decomposed run's split of the particles (null: every
        //  particle is this process's)
        autoPtr<particleExchange> exchange_;

        //- The ghosts' cut-off: 2 rMax + skin at least (m)
        scalar ghostCut_;

        //- Ghosts kept this much further (in Dmax) for another module's
        //  forces (a coupling's imprint and lubrication)
        scalar ghostMarginD_;

        //- What a snapshot keeps (the watchdog's last good state)
        struct state
        {
            particleCloud cloud;
            neighbourList list;
            label nSteps;
            List<vector> wallDisplacement;
            List<vector> wallForce;
            bool external;
            autoPtr<particleExchange> exchange;
            label nPairContacts;
            label nWallContacts;
            scalar maxOverlap;
        };
        autoPtr<state> snapshot_;


    // Private Member Functions

        //- Shortest contact time; sets tc_, stiffest_ and dt_
        void setTimeStep();

        //- Make the neighbour list for the current particles
        void makeList();

        //- external_ from the current external forces and torques
        void checkExternal();

        //- A decomposed run's list build: the particles redistributed
        //  (initial: from the whole cloud every process holds), sorted,
        //  their ghosts made, the list built (collective)
        void rebuildDecomposed(const bool initial);

        //- step() of a decomposed run
        void stepDecomposed(const scalar dt);

        //- The end of a step: the contact statistics, the extra forces
        //  and their kick, the step count
        void finishStep(contactData& s, const scalar dt);

        //- contacts() of a decomposed run
        void contactsDecomposed
        (
            DynamicList<labelPair>& pairs,
            labelList& wallContacts
        ) const;


        // Steps of step()

            //- The kernel's view of the particle, list and wall arrays
            //  (again after a rebuild, which reorders the particles)
            void setArrays(contactData& s, List<vector*>& wallHist);

            //- First half kick and drift of the particles i0 .. i1 - 1,
            //  periodic positions wrapped; returns their largest
            //  displacement squared since the last build
            scalar kickDrift(const label i0, const label i1, const scalar dt);

            //- Some particle moved more than skin/2 since the last build
            //  (d2: the largest displacements squared of the threads)
            bool listExpired(const std::vector<scalar>& d2);

            //- Forces of i0 .. i1 - 1 set to gravity, torques to zero,
            //  before the contacts add theirs
            void initForces
            (
                const contactData& s,
                const label i0,
                const label i1
            ) const;

            //- Second half kick of the particles i0 .. i1 - 1
            void kick(const label i0, const label i1, const scalar hdt);


public:

    // Constructors

        //- Read the parameters (not the particles) from the dictionary,
        //  which must outlive the solver, in the box
        demSolver(const dictionary& dict, const boxDomain& box);


    // Member Functions

        // Set-up

            //- The particles to fill before initialise(). Non-const access
            //  may set external forces, so they are read from then on
            particleCloud& cloud()
            {
                external_ = true;
                return cloud_;
            }

            //- External force and torque per particle (the coupling hook)
            //- Forces to add at every step with the contacts (nullptr:
            //  none); the object must outlive its use
            void setExtraForces(extraForces* extra) { extra_ = extra; }

            //- Decomposed: the ghosts' positions and velocities from their
            //  owners as they are now (collective). A step leaves them
            //  with the velocities of its force evaluation, half a kick
            //  before the owners' end of step
            void updateGhosts()
            {
                if (exchange_)
                {
                    exchange_->updateGhosts(cloud_);
                }
            }

            //- Keep ghosts margin*Dmax beyond the contacts' cut-off
            //  (before initialise)
            void setGhostMargin(const scalar margin)
            {
                ghostMarginD_ = margin;
            }

            //- A position became non-finite in the last step (which
            //  stopped there: no neighbour search from it)
            bool nonFinite() const { return nonFinite_; }

            //- The fastest particle (m/s; not finite if a speed is not)
            scalar maxSpeed() const;

            //- Keep a copy of the state: particles, neighbour list and
            //  contact history, walls and counters
            void snapshot();

            //- Go back to the copy (nothing if none was kept)
            void restoreSnapshot();

            //- Add mass (kg) and moment of inertia (kg m^2) to each
            //  particle in the integration, until called again or the
            //  masses are reset (a coupling's fluid moved with them)
            void setAddedInertia
            (
                const scalarField& mass,
                const scalarField& inertia
            );

            vectorField& externalForce()
            {
                external_ = true;
                return cloud_.fExt;
            }
            vectorField& externalTorque()
            {
                external_ = true;
                return cloud_.torqueExt;
            }

            //- Refuse particles overlapping a wall by more than 1e-3 D
            //  (fileDict: the particle file, for the message)
            void checkWalls(const dictionary& fileDict) const;

            //- Split the particles between the processes with the blocks
            //  of a decomposition (none if it is one block), before
            //  initialise() or readContacts()
            void decompose(const boxDecomposition& decomposition);

            //- Masses, list, time step and the forces of the initial state
            //  (no history increment)
            void initialise();


        // Evolution

            //- One velocity-Verlet step of size dt
            void step(const scalar dt);

            //- After particles were changed from outside (positions,
            //  velocities): rebuild the list and recompute the forces,
            //  without a history increment
            void refresh();


        // Access

            const dictionary& dict() const { return dict_; }
            scalar rho() const { return rho_; }
            const boxDomain& domain() const { return *domain_; }
            const contactModel& model() const { return *model_; }
            const particleCloud& cloud() const { return cloud_; }
            const neighbourList& neighbours() const { return *list_; }

            //- Whether the particles are split between processes
            bool decomposed() const { return exchange_.valid(); }

            //- The split (decomposed only)
            const particleExchange& exchange() const { return *exchange_; }

            //- Ghosts are kept within this distance of the block (m)
            scalar ghostCut() const { return ghostCut_; }

            //- The neighbour list's skin (m)
            scalar skin() const { return list_->skin(); }

            //- The particles of this process: the first nOwned() of the
            //  cloud (all of them unless decomposed; the rest are ghost
            //  copies of other processes' particles)
            label nOwned() const
            {
                return exchange_ ? exchange_->nOwned() : cloud_.size();
            }

            scalar contactTime() const { return tc_; }
            const word& stiffestContact() const { return stiffest_; }
            scalar deltaT() const { return dt_; }
            label nSteps() const { return nSteps_; }

            const List<vector>& wallForce() const { return wallForce_; }
            const List<vector>& wallDisplacement() const
            {
                return wallDisplacement_;
            }

            label nPairContacts() const { return nPairContacts_; }
            label nWallContacts() const { return nWallContacts_; }
            scalar maxOverlap() const { return maxOverlap_; }

            //- Solid fraction of the box
            scalar solidFraction() const;

            //- Number of particles of all processes
            label nParticles() const;

            //- Kinetic energy of the particles of all processes (J)
            scalar kineticEnergy() const;

            //- The particles of all processes, in id order (decomposed:
            //  gathered, collective; otherwise the cloud reordered)
            void gather(particleCloud& all) const;

            //- The touching particle pairs (overlap > 0, periodic images
            //  included) and the number of wall contacts of each particle.
            //  Decomposed: of all processes (collective), the particles
            //  numbered by id
            void contacts
            (
                DynamicList<labelPair>& pairs,
                labelList& wallContacts
            ) const;

            //- Describe the set-up
            void print(Ostream& os) const;


        // Restart state (exact binary)

            void writeParticles(Ostream& os) const;
            void writeContacts(Ostream& os) const;

            //- Read the particles (sizes from the stream)
            void readParticles(Istream& is);

            //- Read the contacts; then the solver is ready to step. A
            //  decomposed solver that read a whole state (a serial run's,
            //  or a run's whose processes held all particles) splits it
            //  here
            void readContacts(Istream& is);

            //- A decomposed run's split (where the ghosts go), written
            //  beside the state; read between readParticles() and
            //  readContacts()
            void writeSplit(Ostream& os) const;
            void readSplit(Istream& is);

            //- Join the states of a decomposed run's processes (for each,
            //  its particle state, split and contacts, in rank order) into
            //  one whole state: the particles in id order, and the contact
            //  histories by the pairs' ids, which readContacts() of any
            //  run takes (its list is then built anew: the continued run
            //  is not bitwise the one that went on split)
            static void joinStates
            (
                const UPtrList<Istream>& states,
                const UPtrList<Istream>& splits,
                const UPtrList<Istream>& contacts,
                Ostream& state,
                Ostream& contactsById
            );
};


} // End namespace dem
} // End namespace Foam

#endif

// ************************************************************************* //
