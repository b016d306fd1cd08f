/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::demParticles

Description
    The discrete-element particle module (type \c particles, library
    libDEM): frictional, polydisperse solid spheres in a box that is
    periodic in some directions and bounded by flat, possibly moving walls
    (plates) in the others; contacts by a run-time selected contact model;
    neighbour search by a Verlet list with a skin built on linked cells;
    velocity-Verlet integration of translation and rotation.

    Input is in SI units (constant/particlesProperties). The time step comes
    from the contact time t_c of the stiffest contact (the shortest over the
    lightest and heaviest particle pairs and each wall): dt = t_c/
    stepsPerContact (default 50), or deltaT if given, which is refused above
    t_c/10. The module gives its step as an upper bound: a host step larger
    than it (the fixed lattice step of a coupled case) is sub-cycled, and
    external forces (externalForce(), e.g. hydrodynamic) are held over the
    sub-steps.

    Integration (velocity Verlet, second order; LAMMPS nve/sphere; see
    dem::demSolver): the contact forces see the half-step velocities; the
    external forces enter both half kicks with their current value, so a
    force held over a host step gives exactly the impulse F_ext dt.

    During the run the largest overlap is watched: overlaps beyond
    overlapWarning D (default 0.05: 5 % of the smaller diameter, where the
    small-deformation contact laws stop being meaningful) are reported in
    the log with the time when first seen.

    Output at write times: <time>/particles/state (particles) and
    <time>/particles/contacts (neighbour list and contact history), exact
    binary: a run split by a restart (startFrom latestTime) ends bitwise
    identical to the unsplit run with the same number of threads. And
    VTK/particles_<time>.vtp with VTK/particles.vtp.series for ParaView.

    The initial particles are read from <startTime>/particles/initial
    (see particleFile; written by createParticles) when the start time has
    no state.

Usage
    In system/controlDict:
    \verbatim
    modules
    {
        particles
        {
            libs    (DEM);
        }
    }
    \endverbatim

    The box, its periodic directions and its plates are those of the case,
    in constant/boxProperties (boxDomain).

    constant/particlesProperties:
    \verbatim
    rho         1165;               // particle density (kg/m^3)
    gravity     (0 0 0);            // m/s^2

    contactModel
    {
        type            linear;     // linear | hertzMindlin
        kn              1000;
        restitution     0.7;
        mu              0.5;
        wallContact     { top { mu 0.3; } }     // optional, per wall
    }

    watchdog
    {
        maxOverlap      0.2;        // overlap/D that stops the run
        maxSpeed        0;          // m/s; 0: 100 x the fastest wall or
                                    // initial particle
        snapshotInterval 1000;      // host steps; 0 keeps no snapshot
    }

    stepsPerContact 50;             // dt = t_c/50 (or deltaT 2e-8;)
    skin            0.1;            // neighbour skin / Dmax
    sortInterval    10;             // list builds between particle sorts
    overlapWarning  0.05;           // report overlaps beyond 5 % of D
    writeVTK        yes;
    \endverbatim

    \table
        Property       | Description                        | Required | Default
        rho            | particle density (kg/m^3)          | yes |
        gravity        | body acceleration (m/s^2)          | no  | (0 0 0)
        contactModel   | the contact model and parameters   | yes |
        stepsPerContact| t_c/dt, >= 10                      | no  | 50
        deltaT         | time step (s), <= t_c/10           | no  |
        skin           | Verlet skin in units of Dmax       | no  | 0.1
        sortInterval   | list builds between sorts (0 never)| no  | 10
        overlapWarning | overlap/D reported                 | no  | 0.05
        watchdog       | maxOverlap, maxSpeed, snapshotInterval | no |
        writeVTK       | VTK poly data at write times       | no  | yes
    decomposition  | parallel runs: split or replicated | no  | split, replicated when coupled
    ghostMargin    | split and coupled: ghosts kept this much (in Dmax)
                     beyond the contacts' cut-off, for the coupling's
                     imprint and lubrication    | no  | 0.25
    \endtable

    In a parallel run (mpirun -np N lbmDemFoam -parallel) the particles
    are split between the processes with the box's blocks of
    system/decomposeParDict (decomposition split: dem::particleExchange;
    each process steps its own particles, with ghost copies of its
    neighbours'), or every process holds and steps all of them
    (decomposition replicated). A case with a coupling to the fluid is
    replicated unless it asks for split: then each process imprints its
    own spheres and its ghosts on its block of the lattice, and the
    ghosts' forces are summed to their owners (lbmDemCoupling). A split
    run writes each
    process's own particles into processor<N>/<time>/particles/, with the
    file split (where its ghosts go), and restarts from them bitwise; it
    also continues a whole state (a serial run's, decomposed by
    decomposeState). The function objects see all particles, gathered;
    the VTK output is one piece per process (VTK/particles_<time>/
    particles_<N>.vtp) with the summary VTK/particles_<time>.pvtp that
    ParaView opens as one, in the series VTK/particles.pvtp.series.

SourceFiles
    demParticles.C

\*---------------------------------------------------------------------------*/

#ifndef demParticles_H
#define demParticles_H

#include "solverModule.H"
#include "demSolver.H"
#include "particleVtkWriter.H"

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class demParticles Declaration
\*---------------------------------------------------------------------------*/

class demParticles
:
    public solverModule
{
    // Private Data

        //- The physics
        dem::demSolver solver_;

        //- Whether the particles were read from a state a run wrote (a
        //  restart), not from the initial packing
        bool restarted_;

        //- Sub-steps per host step and their size
        label nSub_;
        scalar dtSub_;

        //- Force of the particles on each wall, mean over the sub-steps
        //  of the last host step (N)
        List<vector> wallForceMean_;

        //- The watchdog: largest overlap/D and speed (m/s) accepted, steps
        //  between snapshots
        scalar watchMaxOverlap_;
        scalar watchMaxSpeed_;
        bool speedLimitGiven_;
        label snapshotInterval_;

        //- Overlap/D reported, and what was seen
        scalar overlapWarning_;
        mutable scalar maxOverlapInterval_;
        scalar maxOverlapRun_;
        label nOverlapSteps_;
        scalar firstOverlapTime_;

        //- A parallel run's particles split between the processes with
        //  the box (decomposition split), not held whole by every one
        bool split_;

        //- All particles gathered (split: for the function objects), and
        //  the time index they are of
        mutable dem::particleCloud all_;
        mutable label allIndex_;

        // Output
        bool writeVTK_;
        mutable autoPtr<dem::particleVtkWriter> vtk_;

        // Timing since the last report, and in all
        mutable scalar kernelSeconds_;
        mutable label reportSteps_;
        scalar totalSeconds_;
        label totalSteps_;


public:

    //- Runtime type information
    TypeName("particles");


    // Constructors

        demParticles
        (
            const word& name,
            Time& runTime,
            const dictionary& moduleDict
        );


    //- Destructor
    virtual ~demParticles() = default;


    // Member Functions

        // Access (for function objects and the coupling)

            //- The physics: particles, walls, contact model, neighbours
            const dem::demSolver& solver() const { return solver_; }

            //- Whether the run continues from a state a run wrote, not
            //  from the initial packing
            bool restarted() const { return restarted_; }

            const boxDomain& domain() const { return solver_.domain(); }

            //- The particles (SoA arrays; the order changes at sorts,
            //  ids do not). Split: this process's own particles (the
            //  first solver().nOwned()) and ghost copies of others'
            const dem::particleCloud& cloud() const { return solver_.cloud(); }

            //- Every particle, in id order: cloud() unless split, then
            //  gathered from all processes (collective; once per step)
            const dem::particleCloud& allParticles() const;

            //- Whether the particles are split between the processes
            bool split() const { return split_; }

            //- Split: the ghosts as their owners are at the end of the
            //  step (for a coupling's imprint of them)
            void updateGhosts() { solver_.updateGhosts(); }

            //- The particles, for a module to carry values with them
            //  (particleCloud::carryScalars) and set its own there
            dem::particleCloud& carrierCloud() { return solver_.cloud(); }

            //- External force and torque per particle (N, N m), applied
            //  at every step and held over sub-steps until changed
            vectorField& externalForce() { return solver_.externalForce(); }
            vectorField& externalTorque()
            {
                return solver_.externalTorque();
            }

            //- Mass (kg) and moment of inertia (kg m^2) added to each
            //  particle, in the cloud's order, in the sub-steps of the
            //  next host steps (a coupling's fluid moved with them)
            void setAddedInertia
            (
                const scalarField& mass,
                const scalarField& inertia
            )
            {
                solver_.setAddedInertia(mass, inertia);
            }

            //- Forces another module adds at every DEM step with the
            //  contacts (nullptr: none); the object must outlive its use
            void setExtraForces(dem::extraForces* extra)
            {
                solver_.setExtraForces(extra);
            }

            //- Sub-steps per host step and their size (s)
            label nSubCycles() const { return nSub_; }

            //- Impose n sub-steps per host step of deltaT (a coupling's
            //  choice); false if that makes the step exceed t_c/10
            bool setSubCycles(const label n, const scalar deltaT);
            scalar subDeltaT() const { return dtSub_; }

            //- Force of the particles on a wall (N), mean over the
            //  sub-steps of the last host step
            const vector& wallForce(const label wallI) const
            {
                return wallForceMean_[wallI];
            }

            //- Largest overlap/D of the run so far
            scalar maxOverlapRun() const { return maxOverlapRun_; }

            //- Raise the watchdog's default speed limit to at least speed
            //  (m/s; a coupling: the speed its lattice carries, named in
            //  why); a limit given as watchdog/maxSpeed stays as given
            void raiseSpeedLimit(const scalar speed, const string& why);


        // solverModule

            virtual scalar deltaT() const { return solver_.deltaT(); }
            virtual bool fixedDeltaT() const { return false; }
            virtual void setDeltaT(const scalar deltaT);
            virtual void evolve();
            virtual void report(Ostream& os) const;
            virtual bool readState();
            virtual bool writeState() const;
            virtual void end();

            virtual label snapshotInterval() const
            {
                return snapshotInterval_;
            }
            virtual string checkState() const;

            //- The watchdog's message for the state with this largest
            //  overlap/D (empty if it passes)
            string checkState(const scalar overlap) const;
            virtual void snapshot() { solver_.snapshot(); }
            virtual void restoreSnapshot() { solver_.restoreSnapshot(); }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
