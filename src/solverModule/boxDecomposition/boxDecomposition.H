/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::boxDecomposition

Description
    How a parallel run (mpirun -np N lbmDemFoam -parallel) splits the box
    among its processes: into nx x ny x nz blocks, one per process, read
    from system/decomposeParDict. There is no mesh, so there is no
    decomposePar step: every process takes its block when the case starts.

    Along each direction the cells are split as evenly as possible, the
    first blocks taking one cell more where the count does not divide.
    Process (rank) numbers run over the blocks with x fastest, then y,
    then z. A serial run is one block.

Usage
    system/decomposeParDict:
    \verbatim
    numberOfSubdomains  2;
    method              simple;         // or hierarchical
    coeffs
    {
        n               (2 1 1);        // blocks in x, y, z
    }
    \endverbatim

    \table
        Property           | Description                     | Required | Default
        numberOfSubdomains | processes (nx ny nz)            | yes |
        method             | simple or hierarchical          | yes |
        coeffs, or simpleCoeffs / hierarchicalCoeffs: |||
        n                  | blocks in x, y and z            | yes |
        order              | hierarchical: accepted; a box's blocks are the
                             same in any order               | no  | xyz
    \endtable

    Graph methods (scotch, metis, ...) are refused: a box lattice is split
    into blocks.

SourceFiles
    boxDecomposition.C

\*---------------------------------------------------------------------------*/

#ifndef boxDecomposition_H
#define boxDecomposition_H

#include "labelVector.H"
#include "vector.H"

namespace Foam
{

class Time;
class dictionary;

/*---------------------------------------------------------------------------*\
                       Class boxDecomposition Declaration
\*---------------------------------------------------------------------------*/

class boxDecomposition
{
    // Private Data

        //- Blocks in each direction
        labelVector blocks_;

        //- This process's rank
        label rank_;


public:

    //- The file a parallel run reads, in system/
    static const word dictName;


    // Constructors

        //- One block (serial)
        boxDecomposition();

        //- From block counts, as process rank (tests, benchmarks)
        boxDecomposition(const labelVector& blocks, const label rank);


    //- The decomposition of this run: read from system/decomposeParDict
    //  in a parallel run (checked against the process count), one block
    //  in a serial one
    static boxDecomposition read(const Time& runTime);

    //- The blocks of a decomposeParDict, checked, for nProcs processes
    //  (-1: as many as its numberOfSubdomains, at least 2)
    static labelVector blocksOf(const dictionary& dict, const label nProcs);


    // Member Functions

        const labelVector& blocks() const { return blocks_; }

        label nBlocks() const
        {
            return blocks_.x()*blocks_.y()*blocks_.z();
        }

        //- More than one block
        bool decomposed() const { return nBlocks() > 1; }

        //- This process's rank
        label rank() const { return rank_; }

        //- Block index of a rank
        labelVector blockOf(const label rank) const;

        //- Rank of a block index
        label rankOf(const labelVector& block) const;

        //- First cell of part i of n cells split into p parts
        static label start(const label n, const label p, const label i);

        //- The part of n cells split into p parts that holds cell c
        static label part(const label n, const label p, const label c);

        //- The cells of a rank's block in a lattice of n cells: first cell
        //  and size in each direction
        void cells
        (
            const labelVector& n,
            labelVector& offset,
            labelVector& size,
            const label rank
        ) const;

        //- This process's cells
        void cells
        (
            const labelVector& n,
            labelVector& offset,
            labelVector& size
        ) const
        {
            cells(n, offset, size, rank_);
        }

        //- Rank holding cell c of a lattice of n cells
        label ownerOfCell(const labelVector& n, const labelVector& c) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
