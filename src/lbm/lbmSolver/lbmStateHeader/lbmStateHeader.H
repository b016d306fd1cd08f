/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::lbm::lbmStateHeader

Description
    The entries of a fluid state file (<time>/fluid/state, class lbmState)
    that come before its populations: the lattice, the precision, the whole
    lattice's cells, for a block of a decomposed lattice the split and the
    block's offset, the steps taken and the wall forces. One definition of
    the file's layout, for the solver that writes and reads its own state
    and for decomposeState that splits and joins them: the two cannot drift
    apart.

SourceFiles
    lbmStateHeader.C

\*---------------------------------------------------------------------------*/

#ifndef lbm_lbmStateHeader_H
#define lbm_lbmStateHeader_H

#include "labelVector.H"
#include "vectorList.H"
#include "word.H"

namespace Foam
{

class Istream;
class Ostream;

namespace lbm
{

/*---------------------------------------------------------------------------*\
                       Class lbmStateHeader Declaration
\*---------------------------------------------------------------------------*/

struct lbmStateHeader
{
    //- The lattice (DdQq) and precision (single or double)
    word lattice;
    word precision;

    //- The whole lattice's cells
    labelVector cells{0, 0, 0};

    //- The split of a decomposed lattice, (1 1 1) for a serial state, and
    //  the first cell of this block
    labelVector blocks{1, 1, 1};
    labelVector offset{0, 0, 0};

    //- Lattice steps taken
    label nSteps = 0;

    //- The forces on the walls
    List<vector> wallForces;


    // Member Functions

        //- The FoamFile class of a fluid state file
        static const char* fileClass() { return "lbmState"; }

        //- A block of a decomposed lattice
        bool decomposed() const { return blocks != labelVector(1, 1, 1); }

        //- Q of DdQq (0 if the name has none)
        label Q() const;

        //- Bytes per population value
        std::size_t valueSize() const
        {
            return precision == "single" ? sizeof(float) : sizeof(double);
        }

        //- Write the entries, the blocks and offset where decomposed
        void write(Ostream& os) const;

        //- Read the entries, refusing a lattice without Q or a precision
        //  other than single or double; the stream is left at the
        //  populations
        void read(Istream& is);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace lbm
} // End namespace Foam

#endif

// ************************************************************************* //
