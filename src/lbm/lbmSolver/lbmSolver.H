/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::lbm::lbmSolver

Description
    Interface of a lattice-Boltzmann solver of one lattice and precision:
    the populations, the boundary passes and the fused kernel. Selected at
    run time by lattice name (D3Q15, D3Q19) and precision (double, single);
    all values here are in lattice units.

    The cell order of moment fields is x fastest, then y, then z.

SourceFiles
    lbmSolver.C

\*---------------------------------------------------------------------------*/

#ifndef lbm_lbmSolver_H
#define lbm_lbmSolver_H

#include "latticeDomain.H"
#include "kernelTypes.H"
#include "solidExchange.H"
#include "scalarField.H"
#include "vectorField.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

namespace Foam
{
namespace lbm
{

/*---------------------------------------------------------------------------*\
                          Class lbmSolver Declaration
\*---------------------------------------------------------------------------*/

class lbmSolver
{
protected:

    // Protected Data

        //- The box (sizes, periodicity, walls; wall velocities in SI)
        const latticeDomain domain_;

        //- Wall velocities in lattice units, per wall
        List<vector> wallU_;

        //- Relaxation rates
        relaxationRates<scalar> rates_;

        //- Body force density (lattice units)
        vector force_;


public:

    //- Runtime type information
    TypeName("lbmSolver");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            lbmSolver,
            domain,
            (
                const latticeDomain& domain,
                const List<vector>& wallU,
                const relaxationRates<scalar>& rates,
                const vector& force
            ),
            (domain, wallU, rates, force)
        );


    // Constructors

        lbmSolver
        (
            const latticeDomain& domain,
            const List<vector>& wallU,
            const relaxationRates<scalar>& rates,
            const vector& force
        );


    //- Select by lattice and precision; errors name the entry of dict
    static autoPtr<lbmSolver> New
    (
        const word& lattice,
        const word& precision,
        const latticeDomain& domain,
        const List<vector>& wallU,
        const relaxationRates<scalar>& rates,
        const vector& force,
        const dictionary& dict
    );

    //- The lattices and precisions available
    static wordList lattices();
    static wordList precisions();


    //- Destructor
    virtual ~lbmSolver() = default;


    // Member Functions

        // Description

            virtual word lattice() const = 0;
            virtual word precision() const = 0;
            virtual label Q() const = 0;

            //- Bytes moved per cell update (read and write of Q values)
            virtual label bytesPerCell() const = 0;

            const latticeDomain& domain() const { return domain_; }
            const relaxationRates<scalar>& rates() const { return rates_; }
            const vector& force() const { return force_; }


        // State

            //- Equilibrium at uniform density and velocity
            virtual void initialise(const scalar rho, const vector& u) = 0;

            //- Equilibrium at per-cell density and velocity
            virtual void initialise
            (
                const scalarField& rho,
                const vectorField& u
            ) = 0;

            //- Steps taken since initialisation
            virtual label nSteps() const = 0;

            //- Density and velocity of every cell
            virtual void moments(scalarField& rho, vectorField& u) const = 0;

            //- First cell whose density is not finite or outside
            //  [rhoMin, rhoMax]; (-1 -1 -1) if none
            virtual labelVector findBadCell
            (
                const scalar rhoMin,
                const scalar rhoMax
            ) const = 0;


        // Evolution

            //- One stream-collide step with boundaries
            virtual void step() = 0;

            //- Watched quantities of the last step that measured them
            //  (stats().step tells which)
            virtual const kernelStats& stats() const = 0;

            //- Measure the watched quantities every n steps (default 1)
            virtual void setStatsInterval(const label n) = 0;

            //- Force on each wall in the last step (momentum exchange,
            //  pressure relative to the reference density)
            virtual const List<vector>& wallForces() const = 0;

            //- Seconds spent since the last call in the exchanges with
            //  other processes: halo transfers (posting, packing, waiting,
            //  unpacking), of it the wait for the neighbours' messages,
            //  and the reductions over the processes
            virtual void exchangeSeconds
            (
                double& halo,
                double& wait,
                double& reduce
            ) const = 0;


        // Partially saturated cells (for a particle coupling)

            //- Allocate the per-cell solid fields; from then on every step
            //  uses the partially saturated cells collision
            virtual void enableSolid() = 0;

            virtual bool solidEnabled() const = 0;

            //- The solid fields and forces of the solver if it runs in
            //  precision Real (float: single, double), else nullptr: the
            //  coupling asks for its precision's exchange by type
            template<class Real>
            solidExchange<Real>* solidExchangeOf()
            {
                return dynamic_cast<solidExchange<Real>*>(this);
            }

            //- The padded grid of the populations and the solid fields
            virtual const latticeGrid& grid() const = 0;


        // Snapshot (watchdog)

            //- Keep a copy of the current state
            virtual void snapshot() = 0;

            //- Step count of the snapshot (-1 if none)
            virtual label snapshotSteps() const = 0;

            //- Go back to the snapshot
            virtual void restoreSnapshot() = 0;


        // I/O (binary, exact)

            //- Write the state: header entries and the raw populations
            virtual void write(Ostream& os) const = 0;

            //- Read a state written by write(); fatal on a mismatch
            virtual void read(Istream& is) = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace lbm
} // End namespace Foam

#endif

// ************************************************************************* //
