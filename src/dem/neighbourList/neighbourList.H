/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::dem::neighbourList

Description
    Verlet half neighbour list with a skin, built by linked cells, and the
    contact history that lives on it.

    A pair of spheres is listed once, in the row of one of them, when
    |x_i - x_j| < r_i + r_j + skin (minimum image across periodic
    directions); the cells are searched with a half stencil. The list stays
    valid until
    a particle has moved more than skin/2 from where it was at the build;
    the integrator measures that and asks for a rebuild.

    Storage is compressed rows (CSR): the neighbours of i are
    nbr[offsets[i] .. offsets[i+1]), and the tangential history of that pair
    is history[k] at the same index k, so the hot loop reads it without any
    map. At a rebuild the history of touching pairs moves to the new list by
    scanning the short old rows of the pair (no tree map either). Walls keep
    one history vector per particle and wall.

    Every sortInterval builds the particles are reordered by cell (linked
    cell order), so that neighbours are close in memory; indices change
    then, ids do not.

    A build runs in steps: bin (cells and the counting sort), sort (every
    sortInterval builds), search (each thread its share of the rows into
    its own buffer), the offsets, and carry history (each thread its
    rows). The steps on shared data run on one thread (omp single) between
    barriers, so build() is called by all threads of a region or serially.

    The list also partitions the particles between threads (contiguous
    index ranges of about equal pair counts): each thread applies the
    forces of its pairs to the particles of its range directly and keeps
    those for particles of other ranges, which their threads add in thread
    order, so the results are deterministic for a given number of threads.

    In a decomposed run (see particleExchange) the list is built over the
    own particles and the ghosts alike; build(cloud, domain, byId) takes
    the pairs' histories by id, since a redistribution changes every
    index, and the kernel skips pairs of two ghosts.

SourceFiles
    neighbourList.C

\*---------------------------------------------------------------------------*/

#ifndef neighbourList_H
#define neighbourList_H

#include "particleCloud.H"
#include "boxDomain.H"
#include "Istream.H"
#include "Ostream.H"
#include <vector>
#include <unordered_map>
#include <cstdint>

namespace Foam
{
namespace dem
{

/*---------------------------------------------------------------------------*\
                        Class neighbourList Declaration
\*---------------------------------------------------------------------------*/

//- Threads for n particles: at most omp_get_max_threads(), at least
//  minParticlesPerThread particles each (small clouds run serially: a
//  barrier costs more than their work, and far more on a loaded machine)
int nThreadsFor(const label n);

//- Particles per thread below which fewer threads are used
constexpr label minParticlesPerThread = 500;


//- Tangential histories of particle pairs by their ids: the key of the
//  pair (a, b) is pairKey(a, b), the history is that of the lower id
//  against the higher (how a decomposed run carries histories across a
//  redistribution of the particles, whose indices all change)
typedef std::unordered_map<std::uint64_t, vector> pairHistories;

inline std::uint64_t pairKey(const label a, const label b)
{
    const std::uint64_t lo(a < b ? a : b), hi(a < b ? b : a);
    return (hi << 32) | lo;
}


class neighbourList
{
    // Private Data

        //- Skin distance (m)
        scalar skin_;

        //- Builds between particle sorts (0: never sort)
        label sortInterval_;

        //- Row offsets (size N + 1) and neighbour indices
        std::vector<label> offsets_;
        std::vector<label> nbr_;

        //- Tangential history per listed pair
        std::vector<vector> history_;

        //- Tangential history per wall and particle
        List<vectorField> wallHistory_;

        //- Positions at the last build
        vectorField x0_;

        //- Number of builds so far
        label nBuilds_;

        //- Thread ranges [start[t], start[t+1]) of particle indices
        mutable labelList threadStart_;


        // Work arrays of a build (shared by the threads that build)

            labelList cellOf_;
            labelList cellStart_;
            labelList cellList_;
            labelList oldIndex_;
            std::vector<label> oldOffsets_;
            std::vector<label> oldNbr_;
            std::vector<vector> oldHistory_;
            std::vector<std::vector<label>> rowBuffer_;
            std::vector<label> rowLength_;
            int nc_[3];
            bool half_;


    // Private Member Functions

        //- Compute threadStart_ for the current thread count
        void partition() const;


        // Steps of a build

            //- Cells of at least the longest listed distance, the cell of
            //  each particle and the counting sort (cellStart_, cellList_)
            void bin(const particleCloud& cloud, const boxDomain& domain);

            //- Reorder the particles and their wall histories in cell
            //  order; oldIndex_ keeps where each one was
            void sort(particleCloud& cloud);

            //- Neighbours of the rows r0 .. r1 - 1 into buf and their
            //  lengths into rowLength_ (half or full stencil)
            void search
            (
                const particleCloud& cloud,
                const boxDomain& domain,
                const label r0,
                const label r1,
                std::vector<label>& buf
            );

            //- Move the history of the rows r0 .. r1 - 1 from the old
            //  list: a pair (a, b) of it is in the row of a or of b
            void carryHistory(const label r0, const label r1);

            //- build() from byId (the pairs' histories by ids: no old
            //  list, no sort) or, null, from the old list
            void buildRows
            (
                particleCloud& cloud,
                const boxDomain& domain,
                const pairHistories* byId
            );

            //- The history of the rows r0 .. r1 - 1 from the pairs' ids
            void carryHistory
            (
                const particleCloud& cloud,
                const pairHistories& byId,
                const label r0,
                const label r1
            );


public:

    // Constructors

        neighbourList(const scalar skin, const label sortInterval);


    // Member Functions

        scalar skin() const { return skin_; }

        label nBuilds() const { return nBuilds_; }

        //- Continue the count of builds (a state whose list is built anew)
        void setBuilds(const label n) { nBuilds_ = n; }

        label nPairs() const { return label(nbr_.size()); }

        //- Size the wall histories (before the first build)
        void setSizes(const label nParticles, const label nWalls);

        //- Rebuild the list (sorting the cloud every sortInterval builds).
        //  Called by all threads of a parallel region it builds in
        //  parallel (orphaned work-sharing); outside one, serially. The
        //  result does not depend on the number of threads.
        void build(particleCloud& cloud, const boxDomain& domain);

        //- Rebuild the list after the particles were redistributed
        //  between processes (a decomposed run: the first nOwned are this
        //  process's, the rest ghost copies of other processes'): no sort
        //  (sortByCell sorts the own ones before the ghosts are added),
        //  the history of each pair from byId. Called like build()
        void build
        (
            particleCloud& cloud,
            const boxDomain& domain,
            const pairHistories& byId
        );

        //- Whether the next build is one that sorts
        bool sortDue() const
        {
            return sortInterval_ > 0 && nBuilds_ % sortInterval_ == 0;
        }

        //- Reorder the particles and their wall histories in cell order
        //  (serially)
        void sortByCell(particleCloud& cloud, const boxDomain& domain);

        //- The touching pairs' histories by their ids (nonzero ones of
        //  pairs with one particle below nOwned at least) into byId
        void historiesById
        (
            const particleCloud& cloud,
            const label nOwned,
            pairHistories& byId
        ) const;

        //- The wall histories (wall, particle), to keep them in step
        //  with the particles when these are exchanged
        List<vectorField>& wallHistories() { return wallHistory_; }

        //- Largest displacement squared since the last build
        //  (minimum image in periodic directions)
        scalar maxDisplacementSqr
        (
            const particleCloud& cloud,
            const boxDomain& domain
        ) const;

        //- Reference positions of the last build
        const vectorField& x0() const { return x0_; }


        // Raw access for the kernels

            const label* offsets() const { return offsets_.data(); }
            const label* nbr() const { return nbr_.data(); }
            vector* history() { return history_.data(); }
            const vector* history() const { return history_.data(); }
            vectorField& wallHistory(const label wallI)
            {
                return wallHistory_[wallI];
            }
            const vectorField& wallHistory(const label wallI) const
            {
                return wallHistory_[wallI];
            }

            //- Thread ranges for the current number of threads
            const labelList& threadStart() const;


        // I/O (exact binary restart)

            void write(Ostream& os) const;
            void read(Istream& is, const label nParticles);
};


} // End namespace dem
} // End namespace Foam

#endif

// ************************************************************************* //
