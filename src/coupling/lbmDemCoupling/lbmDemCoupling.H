/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::lbmDemCoupling

Description
    Resolved coupling of the lattice-Boltzmann fluid and the DEM particles
    (module type \c coupling, library libLBMDEM) by partially saturated
    cells (Noble & Torczynski 1998, as used by Galindo-Torres 2013).

    The coupling steps both modules, in this order, once per lattice step:
    \verbatim
        imprint the spheres on the lattice (solid fraction, weighting B,
            solid velocity v + omega x r, periodic images)
        fluid: one stream-collide step, partially saturated cells
        hydrodynamic force and torque of each sphere, summed over its cells
            (+ lubrication below the resolved gap, if selected)
        particles: the DEM sub-steps of one lattice step, contacts at every
            sub-step, hydrodynamic forces held
    \endverbatim
    Moving spheres are imprinted, and their cells' forces summed, plane by
    plane inside the fluid's sweep of the lattice (each plane just before
    and just after the kernel sweeps it, in cache); fixed spheres are
    imprinted once. The results are the same either way.

    Both modules read the case's one box (constant/boxProperties): the
    fluid's moving bounce-back walls and the particles' plates are the same
    walls by construction.

    In a parallel run every process imprints the spheres, and their
    periodic images across split x and y, that reach its block of the
    lattice. How it holds the particles is the particle module's choice
    (constant/particlesProperties decomposition):
    - replicated (the default): every process holds all particles and
      steps the same DEM; the force and torque on each sphere are summed
      over the processes before the DEM step. Split across a non-periodic
      z only (a shear cell split across its gap), the sums are taken
      process after process in the serial sum's plane order, and the run
      is the serial run, bitwise; split otherwise, they are summed in a
      tree and agree to round-off. Each process holds and sums all N
      particles: for boxes of up to some 1e4 spheres.
    - split: each process holds its own particles and ghost copies of its
      neighbours' within 2 Rmax + skin + ghostMargin of its block, which
      covers every sphere that reaches its cells and every lubricated
      pair. It imprints those; the ghosts' parts of the force, torque and
      slaved fluid are added to their owners' (particleExchange::
      addToOwners), each process steps its own, and the lubrication of a
      pair with a ghost is kept on the own particle's side. The traffic
      is the ghosts', not N: for large boxes. It agrees with serial to
      round-off.

    Refused before the first step: particles smaller than
    minCellsPerDiameter cells (default 4: the partially saturated cells drag
    error grows quickly below), a relaxation time above 1.5 (the hydrodynamic
    radius of partially saturated cells shrinks with tau: drag -5 % at 1.5,
    -10 % at 3 for 16 cells per diameter), overlapping particles at start.

Usage
    system/controlDict:
    \verbatim
    modules
    {
        fluid       { libs (LBM); }
        particles   { libs (DEM); }
        coupling    { libs (LBMDEM); }      // after the two it couples
    }
    \endverbatim

    constant/couplingProperties:
    \verbatim
    fluid               fluid;          // module names
    particles           particles;
    solidFraction       planeCut;       // planeCut | exact | subSampled | edgeLength
    subSampledCoeffs    { n 4; }
    weighting           NobleTorczynski;    // or fraction (B = gamma)
    minCellsPerDiameter 4;
    lubrication         none;           // or { type NguyenLadd; ... }
    particleMotion      free;           // or fixed
    subCycles           auto;           // DEM steps per lattice step, or n
    slavedFluid         implicit;       // or lagged
    solidFractionInterval 1;            // lattice steps per new geometry
    \endverbatim

    \table
        Property      | Description                          | Required | Default
        fluid         | name of the fluid module             | no  | fluid
        particles     | name of the particle module          | no  | particles
        solidFraction | covered-fraction method              | no  | planeCut
        weighting     | B(gamma): NobleTorczynski or fraction| no  | NobleTorczynski
        minCellsPerDiameter | smallest D/dx accepted         | no  | 4
        subCycles     | DEM sub-steps per lattice step: auto
                        (from the particles' own step, by default
                        t_c/stepsPerContact = t_c/50) or n, refused
                        if the DEM step exceeds t_c/10       | no  | auto
        maxOverlap    | overlap/D accepted at start          | no  | 1e-3
        lubrication   | lubrication correction               | no  | none
        particleMotion| free, or fixed: particles keep the positions and
                        velocities read (the fluid sees them move, they do
                        not; for drag and torque on prescribed spheres)
                                                               | no  | free
        slavedFluid   | implicit: the fluid that the collision slaves to a
                        sphere is accelerated with it in its DEM sub-steps
                        (see slavedFluidInertia); lagged: its inertia comes
                        with the next lattice step's force, which makes
                        dense frictional packings blow up | no  | implicit
        solidFractionInterval | lattice steps between two computations
                        of the spheres' cells and fractions; between
                        them each sphere keeps the cells of the last one,
                        with its present velocity and centre (an
                        approximation that saves part of the imprint;
                        its cost and error are in doc/performance.md).
                        Serial runs only. A restart, and the watchdog's
                        restore, compute the geometry afresh at their
                        first step, so a restarted run is not the
                        uninterrupted one bit for bit | no  | 1
    \endtable

SourceFiles
    lbmDemCoupling.C

\*---------------------------------------------------------------------------*/

#ifndef lbmDemCoupling_H
#define lbmDemCoupling_H

#include "solverModule.H"
#include "lbmFluid.H"
#include "demParticles.H"
#include "particleImprint.H"
#include "lubricationModel.H"
#include "slavedFluidInertia.H"
#include "lubricationForces.H"

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class lbmDemCoupling Declaration
\*---------------------------------------------------------------------------*/

class lbmDemCoupling
:
    public solverModule
{
    // Private Data

        //- The coupled modules
        lbmFluid& fluid_;
        demParticles& particles_;

        //- Covered-fraction method and the imprint
        autoPtr<coupling::solidFractionModel> fraction_;
        autoPtr<coupling::particleImprint> imprint_;

        //- Lubrication (null: off), added at every DEM sub-step
        autoPtr<coupling::lubricationModel> lubrication_;
        autoPtr<coupling::lubricationForces> lubricationForces_;

        //- Hydrodynamic force and torque of the last step (SI), in the
        //  particle order of that step
        vectorField force_;
        vectorField torque_;

        //- The own particles of that step (split: the first of force_;
        //  the DEM's sub-steps may have moved particles away since)
        label nForced_;

        //- Particles move (free) or stay as read (fixed: prescribed
        //  velocities, for drag and torque validation)
        bool fixedParticles_;

        //- The imprint has been made (once is enough for fixed particles)
        bool imprinted_;

        //- The inertia of the fluid slaved to the spheres taken in the
        //  step that accelerates them (slavedFluid implicit), or one
        //  lattice step late (lagged)
        bool implicitSlaved_;
        coupling::slavedFluidInertia slaved_;

        //- Lubrication force on each fluid wall in the last step (N)
        List<vector> lubricationWallForce_;

        //- Lattice steps per computed cover of the spheres, and the steps
        //  the present cover has served; the particle ids of that cover
        //  and, where the DEM has reordered the particles since, the
        //  present index of each of its spheres (empty: the same order)
        label solidFractionInterval_;
        label coverAge_;
        labelList coverIds_;
        labelList coverOrder_;

        //- The cover's centres (cells, in its order) read from a restart,
        //  until its geometry is remade at the first step
        vectorField restartCover_;

        //- In a decomposed lattice: the particle of each sphere imprinted
        //  on this process's block (periodic images across split
        //  directions are spheres of their own)
        labelList blockParticle_;

        //- Timing since the last report (s): imprint, fluid, forces, DEM
        mutable scalar seconds_[4];
        mutable label reportSteps_;


    // Private Member Functions

        //- Lookup a module by the name in couplingProperties
        template<class ModuleType>
        ModuleType& lookupModule(const word& key, const word& deflt);

        //- Largest overlap/D between particles (linked cells)
        scalar maxOverlap() const;

        //- Refuse what the coupling cannot resolve: particles below
        //  minCellsPerDiameter, tau above the drag's range, an initial
        //  packing that overlaps
        void checkCase() const;

        //- The settings, for the log
        void printSummary(const word& weightingName) const;

        //- Imprint the particles of time t, each where it reaches this
        //  process's block
        void imprintParticles(const bool byPlanes);

        //- Whether the last cover can serve this step: its age, and the
        //  same particles (coverOrder_ set where reordered)
        bool keepCover();

        //- Values of the cover's spheres in the present particle order
        template<class Type>
        void toParticleOrder(Field<Type>& values) const;

        //- The hydrodynamic force and torque (lattice units) of the
        //  last step on each particle, summed over the blocks it reaches
        void particleForces();

        //- The fluid slaved to each particle, summed over its blocks
        void slavedFluid(scalarField& volume, scalarField& moment) const;

        //- The sums over the blocks can be taken in the serial sum's order
        //  (a split across a non-periodic z only, the particles replicated)
        bool sumsInPlaneOrder() const;

        //- Split particles: refuse what the split cannot hold (ghosts that
        //  do not cover the imprint or lubrication, fixed particles)
        void checkSplit() const;

        //- Sum per-sphere values over the blocks into sums (nv values of
        //  n particles, value by value): blockSums(parts, accumulate) gives
        //  this block's sums of each sphere, onto the parts' values if
        //  accumulate. In plane order across the processes where
        //  sumsInPlaneOrder (the serial run's bits), else in a tree
        template<class Type, class SumFunc>
        void sumOverBlocks
        (
            List<Type>& sums,
            const label n,
            const SumFunc& blockSums
        ) const;

        //- The walls as the lubrication model takes them
        List<coupling::lubricationModel::wall> lubricationWalls() const;


public:

    //- Runtime type information
    TypeName("coupling");


    // Constructors

        lbmDemCoupling
        (
            const word& name,
            Time& runTime,
            const dictionary& moduleDict
        );


    //- Destructor
    virtual ~lbmDemCoupling() = default;


    // Member Functions

        // Access

            const lbmFluid& fluid() const { return fluid_; }
            const demParticles& particles() const { return particles_; }
            //- The covered fraction of each fluid cell in the last step,
            //  min(1, sum over the spheres), lattice cells x fastest, then
            //  y, then z (the order of lbmFluid::fields)
            tmp<scalarField> solidFraction() const;

            //- Cells with solid, and their covered volume (cells), in the
            //  last step
            label nCoveredCells() const { return imprint_->nCovered(); }
            scalar solidVolume() const { return imprint_->solidVolume(); }

            //- Hydrodynamic force and torque on each particle (N, N m) in
            //  the last step, in the particle order of that step
            const vectorField& hydrodynamicForce() const { return force_; }
            const vectorField& hydrodynamicTorque() const { return torque_; }

            //- This process's own particles in those (the first ones;
            //  split, the rest are ghosts)
            label nForced() const { return nForced_; }

            //- Lubrication force on a wall of the fluid in the last step
            const vector& lubricationWallForce(const label wallI) const
            {
                return lubricationWallForce_[wallI];
            }

            bool lubrication() const { return lubrication_.valid(); }

            bool fixedParticles() const { return fixedParticles_; }

            //- Mean seconds per step since the last report of the
            //  imprint, the fluid step (partially saturated sweep and
            //  boundaries, less what the imprint and the forces take
            //  inside it), the forces and the DEM sub-steps
            FixedList<scalar, 4> stepSeconds() const;


        // solverModule

            virtual scalar deltaT() const { return GREAT; }

            //- After the particles got the host step: impose subCycles
            virtual void setDeltaT(const scalar deltaT);
            virtual void evolve();
            virtual void report(Ostream& os) const;
            virtual bool readState();
            virtual bool writeState() const;
            //- (the slaved fluid's values are carried by the particles,
            //  whose module keeps their snapshot)
            virtual void restoreSnapshot()
            {
                coverAge_ = solidFractionInterval_;
            }

            //- Join the states of a run with the particles split between
            //  processes (each after its header) into one whole state
            //  (decomposeState -reconstruct)
            static void joinStates
            (
                const UPtrList<Istream>& parts,
                Ostream& os
            );

            //- Momentum given to the slaved fluid and not yet returned
            //  (kg m/s), of all particles: fluid + particles + this is
            //  conserved
            vector outstandingMomentum() const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
