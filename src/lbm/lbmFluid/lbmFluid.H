/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::lbmFluid

Description
    The lattice-Boltzmann fluid module (type \c fluid, library libLBM): a
    box lattice with its own grid (no finite-volume mesh), periodic faces
    and moving or fixed walls, an optional uniform body force, advanced by
    a fused in-place stream-collide kernel in the selected lattice,
    collision operator and precision.

    Input is in SI units (constant/fluidProperties); lattice units are
    derived from the cell size and one of tau, Ma or deltaT, and printed.
    Set-ups outside the stability envelope (stabilityGuard) stop before
    the first step. During the run a watchdog stops on a NaN or a density
    excursion (checked every checkInterval steps, as part of the kernel),
    names the cell and step, and writes the last state of every module that
    passed the checks (snapshots taken together every snapshotInterval
    steps, see solverModuleList), never over the start time's inputs.

    With transientSteps > 0 an excursion beyond maxDensityDeviation is
    tolerated while it stays within hardDensityDeviation, the largest
    lattice Mach number within transientMach, and it falls back within
    transientSteps steps: in dense sheared packings the fluid that the
    partially saturated cells slave to spheres pressed together, or onto
    a plate, strays that far at a contact and recovers in a calm flow
    (phi 0.60 at 1056 1/s: up to 0.233 for up to 820 steps, Ma 0.008),
    where a runaway accelerates the fluid (a dense run with the slaved
    fluid's inertia lagged: Ma 0.32 at a deviation of 0.27). Each
    tolerated excursion is logged (its peak, how long it lasted), no
    snapshot is taken during one, and the run's end sums them up.
    transientSteps 0 (the default) stops at the first check beyond
    maxDensityDeviation.

    Output at write times: the restart state (time/fluid/state, binary,
    exact: a split run ends bitwise identical to an unsplit one) and,
    optionally, density and velocity as VTK image data in VTK/ with a
    ParaView series file.

    In a parallel run (lbmDemFoam -parallel) each process holds the block
    of the lattice that system/decomposeParDict gives it (boxDecomposition),
    writes its state to processor<N>/<time>/fluid/state and its VTK piece
    under VTK/fluid_<time>/, rank 0 the summary VTK/fluid_<time>.pvti; the
    wall stresses and the watchdog are those of the whole lattice, and the
    progress line adds process 0's time in the halo exchange and the
    reductions.

Usage
    The box, its periodic faces and its walls are those of the case, in
    constant/boxProperties (boxDomain); its lengths must be whole numbers
    of cells.

    constant/fluidProperties:
    \verbatim
    lattice     D3Q15;          // D3Q15 | D3Q19
    collision   TRT;            // BGK | TRT, or { type TRT; magic 0.1875; }
    precision   double;         // double | single

    dx          2e-5;           // cell size (m)
    rho         1165;           // density (kg/m^3)
    mu          0.0206;         // dynamic viscosity (Pa s), or nu (m^2/s)
    tau         0.8;            // or Ma 0.05; or deltaT 1e-6; (s)

    acceleration    (0 0 0);    // body force per unit mass (m/s^2)
    initialFlow     uniform;    // uniform (initialU) or couette
    initialU        (0 0 0);    // initial velocity (m/s)

    watchdog
    {
        maxDensityDeviation 0.2;    // |rho/rho0 - 1| allowed
        transientSteps      0;      // steps an excursion beyond it may last
        hardDensityDeviation 0.3;   // never allowed (with transientSteps)
        transientMach       0.1;    // nor beyond it with a lattice Mach above
        checkInterval       10;     // steps between checks
        snapshotInterval    1000;   // steps; 0 keeps no snapshot
    }

    writeVTK    yes;
    \endverbatim

    \table
        Property   | Description                         | Required | Default
        lattice    | velocity set                        | no  | D3Q15
        collision  | collision operator                  | no  | TRT
        precision  | kernel precision                    | no  | double
        dx         | cell size (m)                       | yes |
        rho        | density (kg/m^3)                    | yes |
        nu or mu   | kinematic (m^2/s) or dynamic (Pa s) viscosity | yes |
        tau, Ma or deltaT | fixes the time step          | yes |
        acceleration | uniform body force (m/s^2)        | no  | (0 0 0)
        initialFlow| uniform, or couette: linear between the
                     walls of the gap                    | no  | uniform
        initialU   | uniform initial velocity (m/s)      | no  | (0 0 0)
        watchdog   | runtime checks                      | no  |
        writeVTK   | VTK image data at write times       | no  | yes
    \endtable

SourceFiles
    lbmFluid.C

\*---------------------------------------------------------------------------*/

#ifndef lbmFluid_H
#define lbmFluid_H

#include "solverModule.H"
#include "latticeUnits.H"
#include "latticeDomain.H"
#include "collisionModel.H"
#include "lbmSolver.H"
#include "latticeVtkWriter.H"
#include "clockValue.H"

namespace Foam
{

/*---------------------------------------------------------------------------*\
                          Class lbmFluid Declaration
\*---------------------------------------------------------------------------*/

class lbmFluid
:
    public solverModule
{
    // Private Data

        //- Unit system
        autoPtr<lbm::latticeUnits> units_;

        //- The box
        autoPtr<lbm::latticeDomain> domain_;

        //- Collision operator
        autoPtr<lbm::collisionModel> collision_;

        //- Body force per unit mass (m/s^2)
        vector acceleration_;

        //- The solver (lattice and precision)
        autoPtr<lbm::lbmSolver> solver_;


        // Watchdog

            scalar maxDensityDeviation_;
            label transientSteps_;
            scalar hardDensityDeviation_;
            scalar transientMach_;
            label snapshotInterval_;
            label checkInterval_;

            //- The excursion under way (start step, -1 if none) and its peak
            label excursionStart_;
            scalar excursionPeak_;

            //- The tolerated excursions so far
            label nTransients_;
            scalar largestTransient_;
            label longestTransient_;



        // Output

            bool writeVTK_;
            mutable autoPtr<lbm::latticeVtkWriter> vtk_;


        // Timing since the last report

            mutable scalar kernelSeconds_;
            mutable label reportSteps_;


    // Private Member Functions

        //- Print the set-up in SI and lattice units
        void printSetup() const;

        //- What the watchdog reports: the reason, the cell and step, and
        //  the fix
        string failure(const string& reason) const;

        //- Stop at the last good state of every module, and explain
        [[noreturn]] void watchdogFail(const string& reason);

        //- Check the current state cell by cell (snapshots, start):
        //  |rho/rho0 - 1| <= maxDeviation and finite everywhere
        bool stateIsGood(labelVector& badCell, const scalar maxDeviation)
            const;

        //- Follow an excursion beyond maxDensityDeviation at a check step:
        //  stop unless it is a tolerated transient
        void watchExcursion
        (
            const scalar rhoMin,
            const scalar rhoMax,
            const scalar Ma,
            const label step
        );

        //- Equilibrium with the linear profile between two walls
        void initialiseCouette();


public:

    //- Runtime type information
    TypeName("fluid");


    // Constructors

        lbmFluid
        (
            const word& name,
            Time& runTime,
            const dictionary& moduleDict
        );


    //- Destructor
    virtual ~lbmFluid() = default;


    // Member Functions

        // Access

            const lbm::latticeUnits& units() const { return *units_; }
            const lbm::latticeDomain& domain() const { return *domain_; }
            const lbm::lbmSolver& solver() const { return *solver_; }
            lbm::lbmSolver& solver() { return *solver_; }

            //- Fastest speed the set-up can reach (walls, body force), m/s
            scalar referenceSpeed() const;

            //- The collision model (its type(): TRT, BGK)
            const lbm::collisionModel& collision() const
            {
                return *collision_;
            }

            //- Force on a wall in the last step (N): momentum exchange,
            //  pressure relative to the reference density
            vector wallForce(const label wallI) const;

            //- Area of the face of a wall (m^2)
            scalar wallArea(const label wallI) const;

            //- Density (kg/m^3) and velocity (m/s) of every cell
            void fields(scalarField& rho, vectorField& U) const;


        // solverModule

            virtual scalar deltaT() const;
            virtual bool fixedDeltaT() const { return true; }
            virtual void evolve();
            virtual void report(Ostream& os) const;
            virtual void end();
            virtual bool readState();
            virtual bool writeState() const;

            virtual label snapshotInterval() const
            {
                return snapshotInterval_;
            }
            virtual string checkState() const;
            virtual bool snapshotReady() const;
            virtual void snapshot() { solver_->snapshot(); }
            virtual void restoreSnapshot() { solver_->restoreSnapshot(); }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
