/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::dem::particleExchange

Description
    The particles of a decomposed run (mpirun -np N lbmDemFoam -parallel)
    split between the processes with the box: each process owns the
    particles whose centres lie in its block of the boxDecomposition, and
    holds ghost copies of the other processes' particles within a cut-off
    of its block (periodic images by the minimum-image rule, as in a serial
    run: a ghost keeps its position in the box).

    The split is remade at every neighbour-list build (as in LAMMPS):
    migrate() sends the particles that left the block, with their wall
    histories and the histories of their pairs, to the process whose block
    now holds them; makeGhosts() then sends each process the particles
    within the cut-off of its block. In between, updateGhosts() refreshes
    the ghosts' positions and velocities at every step. With the cut-off
    2 rMax + skin, every pair that can touch before the next build has an
    own particle on each process that computes it, since no particle moves
    more than skin/2 between builds.

    Messages go through OpenFOAM's PstreamBuffers (non-blocking), in rank
    order, so that every process receives its ghosts in the same order in
    every run.

    The blocks are those of the boxDecomposition split evenly in length
    (the lattice's cells split with the first blocks one cell larger: the
    coupling asks for a cut-off that covers the difference).

SourceFiles
    particleExchange.C

\*---------------------------------------------------------------------------*/

#ifndef particleExchange_H
#define particleExchange_H

#include "particleCloud.H"
#include "boxDomain.H"
#include "boxDecomposition.H"
#include "neighbourList.H"

namespace Foam
{
namespace dem
{

/*---------------------------------------------------------------------------*\
                       Class particleExchange Declaration
\*---------------------------------------------------------------------------*/

class particleExchange
{
    // Private Data

        //- The blocks and this process's rank
        boxDecomposition decomposition_;

        //- The box
        vector L_;
        bool periodic_[3];

        //- Block boundaries along each direction (blocks + 1 values)
        List<scalarList> bounds_;

        //- Own particles (indices) whose ghosts each process holds
        labelListList sendTo_;

        //- Where each process's ghosts start in the cloud, and how many
        labelList ghostStart_;
        labelList ghostSize_;

        //- Particles owned (the first ones of the cloud)
        label nOwned_;


    // Private Member Functions

        //- The block along direction d that holds coordinate c
        label blockAlong(const direction d, const scalar c) const;

        //- Distance along direction d from c to block b (periodic images
        //  included), zero inside
        scalar distanceAlong
        (
            const direction d,
            const scalar c,
            const label b
        ) const;

        //- Send the particles idx of the cloud (with their wall
        //  histories) into a stream
        static void pack
        (
            Ostream& os,
            const particleCloud& cloud,
            const List<vectorField>& wallHistory,
            const labelUList& idx
        );

        //- Keep the particles idx (and their wall histories) as this
        //  process's own, without ghosts
        void keepOnly
        (
            particleCloud& cloud,
            List<vectorField>& wallHistory,
            const labelUList& idx
        );

        //- Send the own particles of sendTo_ to the processes that hold
        //  them as ghosts and append those received (ghostStart_,
        //  ghostSize_), in rank order
        void sendGhosts
        (
            particleCloud& cloud,
            List<vectorField>& wallHistory
        );

        //- Append the particles of a stream (and their wall histories)
        static void unpack
        (
            Istream& is,
            particleCloud& cloud,
            List<vectorField>& wallHistory
        );


public:

    // Constructors

        particleExchange
        (
            const boxDomain& domain,
            const boxDecomposition& decomposition
        );


    // Member Functions

        const boxDecomposition& decomposition() const
        {
            return decomposition_;
        }

        //- The rank that owns a particle at x
        label ownerOf(const vector& x) const;

        //- Own particles: the first nOwned() of the cloud
        label nOwned() const { return nOwned_; }

        //- Ghosts: the particles after nOwned()
        label nGhosts(const particleCloud& cloud) const
        {
            return cloud.size() - nOwned_;
        }

        //- From a cloud that every process holds whole (the initial
        //  particles), keep this process's own ones, in their order
        void keepOwned(particleCloud& cloud, List<vectorField>& wallHistory);

        //- Drop the ghosts and send the own particles that left the block
        //  to their new owners, with their wall histories and the pair
        //  histories in byId that involve them; receive those that came
        //  in, appended after the staying ones (collective)
        void migrate
        (
            particleCloud& cloud,
            List<vectorField>& wallHistory,
            pairHistories& byId
        );

        //- Append ghost copies of the other processes' particles within
        //  cut of this block (collective); their wall histories are zero
        void makeGhosts
        (
            particleCloud& cloud,
            List<vectorField>& wallHistory,
            const scalar cut
        );

        //- Refresh the ghosts' positions, velocities and angular
        //  velocities from their owners (collective)
        void updateGhosts(particleCloud& cloud) const;

        //- The reverse of updateGhosts (collective): add each ghost's
        //  values (a coupling's force summed over this block's cells) to
        //  its owner's. values holds nBlocks blocks of one value per
        //  particle of the cloud, own then ghosts (one message per
        //  process for all blocks); the owners add what they receive in
        //  rank order, so every run sums in the same order
        template<class Type>
        void addToOwners(UList<Type>& values, const label nBlocks = 1)
            const;

        // Restart state: which ghosts go where (the own particles are the
        // particle state's), so that a restart rebuilds the same ghosts in
        // the same order and reads the neighbour list as written

            void write(Ostream& os) const;

            //- Read what write() wrote and make the ghosts again
            //  (collective); the cloud holds the own particles
            void restore(Istream& is, particleCloud& cloud);

        //- Describe the split
        void print(Ostream& os, const particleCloud& cloud) const;
};


} // End namespace dem
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "particleExchangeTemplates.C"
#endif

#endif

// ************************************************************************* //
