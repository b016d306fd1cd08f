/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::lbm::LbmSolver

Description
    The lattice-Boltzmann solver of lattice L in precision Real: populations
    in one ghost-padded structure-of-arrays block per direction, advanced
    in place by the AA-pattern kernel (streamCollideAA.H).

    Boundaries live on the ghost layer, as two lists of links built once:
    - periodic links copy a ghost slot from (before an odd step) or to
      (after it) its periodic image;
    - wall links bounce back half-way with Ladd's moving-wall term
      t_i = 2 w_i rho0 (c_i . u_w)/c_s^2, and sum the momentum exchange
      into the force on each wall.
    After an even (local) step the post-collision populations that leave
    through the boundary are written into the ghosts that the next odd
    step reads (boundaries<true>, "fill"); after an odd step the
    populations written into ghosts are brought back (boundaries<false>,
    "fix"). Each boundary population is touched once per step, so the wall
    force of every step is known when the step ends.

    In a parallel run the solver holds one block of the lattice
    (latticeDomain::localN, at latticeDomain::offset). A ghost whose image
    is another process's cell is a halo link: the fill sends the image
    populations from their owner to the ghost, the fix sends the ghost
    populations back to the image, both through Pstream's non-blocking
    transfers, one message per neighbour process, posted before the local
    periodic copies and completed after them. Walls, the wall forces
    (summed over processes) and the watched quantities are those of the
    whole lattice, so a parallel run is the serial one, bitwise in its
    populations.

    With a particle coupling the solver is also the coupling's
    solidExchange<Real>: the partially saturated cells' fields and forces
    in its own precision.

SourceFiles
    LbmSolver.C

\*---------------------------------------------------------------------------*/

#ifndef lbm_LbmSolver_H
#define lbm_LbmSolver_H

#include "lbmSolver.H"
#include "streamCollideAA.H"
#include "alignedArray.H"
#include <vector>
#include <utility>

namespace Foam
{
namespace lbm
{

/*---------------------------------------------------------------------------*\
                          Class LbmSolver Declaration
\*---------------------------------------------------------------------------*/

template<class L, class Real>
class LbmSolver
:
    public lbmSolver,
    public solidExchange<Real>
{
    // Private Data

        //- Padded grid
        latticeGrid grid_;

        //- Populations (shifted by their weights), Q blocks
        alignedArray<Real> f_;

        //- Snapshot of f_ for the watchdog
        alignedArray<Real> snapshot_;

        //- Partially saturated cells (when a coupling enables them):
        //  blocks B, u_x, u_y, u_z, and the force on the solid (3 blocks)
        alignedArray<Real> solid_;
        alignedArray<Real> solidForce_;

        //- Rows with solid (see lbmSolver::solidRows)
        std::vector<char> solidRows_;

        //- Supplier of the solid fields plane by plane (instead of solid_
        //  and solidForce_), if set
        solidPlaneSource<Real>* solidPlanes_ = nullptr;

        //- Each plane's mass in a sweep by planes (summed in plane order)
        std::vector<double> planeMass_;

        //- Steps since initialisation, and of the snapshot
        label nSteps_;
        label snapshotSteps_;

        //- Steps between measurements of the watched quantities
        label statsInterval_;

        //- Watched quantities of the last step
        kernelStats stats_;

        //- Force on each wall in the last step
        List<vector> wallForces_;

        //- A periodic link: the ghost slot and the slot of its image
        //  (slot-resolved indices)
        typedef std::pair<std::ptrdiff_t, std::ptrdiff_t> periodicLink;

        //- Periodic links in runs of equally spaced slots: ghost and image
        //  (slot-resolved indices) of the first, the run length and the
        //  spacing (1 along a ghost row, one row along a ghost column of
        //  a periodic x, whose links would otherwise be single slots)
        struct periodicRun
        {
            std::ptrdiff_t ghost;
            std::ptrdiff_t image;
            std::ptrdiff_t length;
            std::ptrdiff_t stride;
        };
        std::vector<periodicRun> periodicRuns_;

        //- Bounce-back links in runs: population i enters cells x..x+n-1
        //  from the wall (slot i of x, slot opp(i) of the ghost x - c_i)
        struct wallRun
        {
            std::ptrdiff_t in;      //!< slot i of the first cell
            std::ptrdiff_t ghost;   //!< slot opp(i) of its ghost
            std::ptrdiff_t length;
            Real term;              //!< moving-wall term t_i
            int dir;                //!< i
        };

        //- Wall runs, grouped by wall
        List<std::vector<wallRun>> wallRuns_;

        //- A halo link while the links are built: this process's ghost
        //  slot, and the image's whole-lattice cell and population
        struct haloLink
        {
            std::ptrdiff_t ghost;
            label image[4];
        };

        //- Consecutive slots: the first and the count
        typedef std::pair<std::ptrdiff_t, std::ptrdiff_t> slotRun;

        //- The links shared with one neighbour process: the slots of
        //  this process's ghosts that its cells feed, and the slots of
        //  this process's cells that feed its ghosts (in the order of its
        //  ghosts), each as runs of consecutive slots (whole ghost rows
        //  where the split is across y or z), with their counts and the
        //  transfer buffers
        struct halo
        {
            label proc;
            std::vector<slotRun> ghosts;
            std::vector<slotRun> images;
            std::ptrdiff_t nGhosts;
            std::ptrdiff_t nImages;
            std::vector<Real> sendBuffer;
            std::vector<Real> receiveBuffer;
        };

        //- Slots as runs of consecutive ones, in their order
        static std::vector<slotRun> slotRuns
        (
            const std::vector<std::ptrdiff_t>& slots
        );

        //- Copy between the populations and a buffer, run by run
        template<bool ToBuffer>
        static void copyRuns
        (
            Real* __restrict__ f,
            const std::vector<slotRun>& runs,
            Real* __restrict__ buffer
        );

        //- Halos by neighbour process (none in a serial run)
        std::vector<halo> halos_;

        //- Seconds in the halo transfers and in the reductions
        mutable double haloSeconds_ = 0;
        mutable double waitSeconds_ = 0;
        mutable double reduceSeconds_ = 0;


    // Private Member Functions

        //- Build the padded grid and the link lists
        void setGrid();

        //- Build the boundary links and merge them into runs
        void setLinks();

        //- True if c is a cell of the box, false for a ghost
        bool inBox(const int c[3]) const;

        //- The periodic image img (whole-lattice cell) of ghost cell g
        //  (of this block), and the wall face it lies beyond (of its first
        //  non-periodic direction out of the box), or -1 if img is a cell
        //  of the box
        label ghostImage(const int g[3], int img[3]) const;

        //- The bounce-back link of population i that enters cell xi from
        //  the ghost of index ghost, at wall wi (a run of length 1)
        wallRun wallLink
        (
            const int i,
            const int xi[3],
            const std::ptrdiff_t ghost,
            const label wi
        ) const;

        //- Append the links of ghost cell g: each population streaming
        //  from g into the block comes from g's periodic image (here or,
        //  as a halo link, per owner process), or, beyond a wall,
        //  bounces back there
        void addGhostLinks
        (
            const int g[3],
            std::vector<periodicLink>& periodicLinks,
            List<std::vector<wallRun>>& wallLinks,
            List<std::vector<haloLink>>& haloLinks
        ) const;

        //- Tell each neighbour which of its populations this process's
        //  ghosts need, and set the halos
        void setHalos(List<std::vector<haloLink>>& haloLinks);

        //- Start the halo transfers of a fill (images to ghosts) or fix
        //  (ghosts to images); returns the first request
        template<bool Fill>
        label startHalos();

        //- Complete them and unpack
        template<bool Fill>
        void finishHalos(const label request);

        //- Sum the wall forces, and reduce the watched quantities if
        //  measured, over the processes
        void reduceOverProcesses(const bool measured);

        //- Sort the periodic links and merge them into runs
        static std::vector<periodicRun> mergePeriodicLinks
        (
            std::vector<periodicLink> links
        );

        //- Sort the links of one wall and merge them into runs
        static std::vector<wallRun> mergeWallLinks
        (
            std::vector<wallRun> links
        );

        //- Boundary pass after an even step (fill) or odd step (fix)
        template<bool Fill>
        void boundaries();

        //- Run the kernel of the given parity
        template<bool Odd, bool Forced>
        void kernel();


public:

    //- Runtime type information
    TypeName("LbmSolver");


    // Constructors

        LbmSolver
        (
            const latticeDomain& domain,
            const List<vector>& wallU,
            const relaxationRates<scalar>& rates,
            const vector& force
        );


    //- Destructor
    virtual ~LbmSolver() = default;


    // Member Functions

        virtual word lattice() const { return L::name; }
        virtual word precision() const;
        virtual label Q() const { return L::Q; }
        virtual label bytesPerCell() const { return 2*L::Q*sizeof(Real); }

        virtual void initialise(const scalar rho, const vector& u);
        virtual void initialise(const scalarField& rho, const vectorField& u);
        virtual label nSteps() const { return nSteps_; }
        virtual void moments(scalarField& rho, vectorField& u) const;
        virtual labelVector findBadCell
        (
            const scalar rhoMin,
            const scalar rhoMax
        ) const;

        virtual void step();
        virtual const kernelStats& stats() const { return stats_; }
        virtual void setStatsInterval(const label n) { statsInterval_ = max(n, label(1)); }
        virtual const List<vector>& wallForces() const { return wallForces_; }
        virtual void exchangeSeconds
        (
            double& halo,
            double& wait,
            double& reduce
        ) const
        {
            halo = haloSeconds_;
            wait = waitSeconds_;
            reduce = reduceSeconds_;
            haloSeconds_ = waitSeconds_ = reduceSeconds_ = 0;
        }

        virtual void snapshot();
        virtual label snapshotSteps() const { return snapshotSteps_; }
        virtual void restoreSnapshot();

        virtual void write(Ostream& os) const;
        virtual void read(Istream& is);


        virtual void enableSolid();
        virtual bool solidEnabled() const { return solid_.size() > 0; }
        virtual Real* solidFieldData() { return solid_.data(); }
        virtual Real* solidForceData() { return solidForce_.data(); }
        virtual char* solidRows() { return solidRows_.data(); }
        virtual void setSolidPlanes(solidPlaneSource<Real>* source)
        {
            solidPlanes_ = source;
        }
        virtual const latticeGrid& grid() const { return grid_; }


        // Access for kernels of other modules (coupling, benchmarks)

            Real* data() { return f_.data(); }
            const Real* data() const { return f_.data(); }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace lbm
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "LbmSolver.C"
#endif

#endif

// ************************************************************************* //
