/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::lbm::latticeDomain

Description
    The case's box (boxDomain: size, periodic directions, walls) on the
    fluid lattice: its size in cells of dx. A wall is a halfway
    bounce-back, moving tangentially with velocity U by Ladd's moving-wall
    rule; walls sit half a cell outside the outermost nodes, so a box of
    length L holds L/dx nodes, and L must be a whole number of cells.

SourceFiles
    latticeDomain.C

\*---------------------------------------------------------------------------*/

#ifndef latticeDomain_H
#define latticeDomain_H

#include "boxDomain.H"
#include "boxDecomposition.H"
#include "labelVector.H"

namespace Foam
{
namespace lbm
{

/*---------------------------------------------------------------------------*\
                        Class latticeDomain Declaration
\*---------------------------------------------------------------------------*/

class latticeDomain
{
public:

    typedef boxDomain::wall wall;


private:

    // Private Data

        //- The box (SI, or cell units if made from cell counts)
        boxDomain box_;

        //- Cells in each direction
        labelVector n_;

        //- The split among processes, and this process's block: its
        //  first cell and cells in each direction (the whole lattice in
        //  a serial run)
        boxDecomposition decomposition_;
        labelVector offset_;
        labelVector localN_;


    // Private Member Functions

        //- Set this process's block; refused if a block has no cells
        void setBlock();


public:

    // Constructors

        //- The box on cells of dx (m); refused unless L is a whole number
        //  of cells
        latticeDomain
        (
            const boxDomain& box,
            const scalar dx,
            const boxDecomposition& decomposition = boxDecomposition()
        );

        //- From cell counts (benchmarks, tests): the box in cell units
        latticeDomain
        (
            const labelVector& n,
            const FixedList<bool, 3>& periodic,
            const List<wall>& walls,
            const boxDecomposition& decomposition = boxDecomposition()
        );


    // Member Functions

        const boxDomain& box() const { return box_; }
        const labelVector& n() const { return n_; }
        const FixedList<bool, 3>& periodic() const { return box_.periodic(); }
        const List<wall>& walls() const { return box_.walls(); }

        //- Interior cell count (whole lattice)
        scalar nCells() const
        {
            return scalar(n_.x())*n_.y()*n_.z();
        }

        const boxDecomposition& decomposition() const
        {
            return decomposition_;
        }

        //- This process's block: first cell and cells in each direction
        const labelVector& offset() const { return offset_; }
        const labelVector& localN() const { return localN_; }

        //- This process's cell count
        label nLocalCells() const
        {
            return localN_.x()*localN_.y()*localN_.z();
        }

        //- Wall index of a face (-1: periodic)
        label faceWall(const label face) const
        {
            return box_.faceWall(face);
        }

        //- Index of a wall by name (-1 if none)
        label findWall(const word& name) const { return box_.findWall(name); }

        //- Fastest wall speed (m/s)
        scalar maxWallSpeed() const { return box_.maxWallSpeed(); }

        //- Smallest wall-to-wall distance in cells (0 if no opposite walls)
        label minWallGap() const;

        //- Print a summary
        void print(Ostream& os, const scalar dx) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace lbm
} // End namespace Foam

#endif

// ************************************************************************* //
