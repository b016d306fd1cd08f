/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::lbm::latticeDomain

Description
    The box of the fluid lattice: its size in cells, and what bounds each of
    its six faces (xMin, xMax, yMin, yMax, zMin, zMax). A face is periodic
    (both faces of a direction listed in 'periodic') or a named wall:
    halfway bounce-back, moving tangentially with velocity U by Ladd's
    moving-wall rule. The walls sit half a cell outside the outermost
    nodes, so a box of length L holds L/dx nodes.

Usage
    \verbatim
    L           (1e-3 1e-3 2e-3);   // box size (m)
    periodic    (x y);              // periodic directions
    walls
    {
        bottom
        {
            face    zMin;
        }
        top
        {
            face    zMax;
            U       (0.05 0 0);     // m/s, tangential; default zero
        }
    }
    \endverbatim

SourceFiles
    latticeDomain.C

\*---------------------------------------------------------------------------*/

#ifndef latticeDomain_H
#define latticeDomain_H

#include "dictionary.H"
#include "vector.H"
#include "labelVector.H"
#include "FixedList.H"
#include "DynamicList.H"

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

    //- A wall on one face of the box
    struct wall
    {
        word name;
        label face;     //!< 0..5 = xMin, xMax, yMin, yMax, zMin, zMax
        vector U;       //!< velocity (m/s), tangential
    };

    //- Face names, in face order
    static const wordList faceNames;

    //- Direction names
    static const wordList directionNames;


private:

    // Private Data

        //- Cells in each direction
        labelVector n_;

        //- Periodic directions
        FixedList<bool, 3> periodic_;

        //- The walls
        List<wall> walls_;

        //- Wall index of each face, -1 if periodic
        FixedList<label, 6> faceWall_;


    // Private Member Functions

        //- Check every face is periodic or a wall, and set faceWall_
        void setFaces(const dictionary* dictPtr);


public:

    // Constructors

        //- From the fluid dictionary and the cell size (m)
        latticeDomain(const dictionary& dict, const scalar dx);

        //- Programmatic (benchmarks, tests)
        latticeDomain
        (
            const labelVector& n,
            const FixedList<bool, 3>& periodic,
            const List<wall>& walls
        );


    // Member Functions

        const labelVector& n() const { return n_; }
        const FixedList<bool, 3>& periodic() const { return periodic_; }
        const List<wall>& walls() const { return walls_; }

        //- Interior cell count
        scalar nCells() const
        {
            return scalar(n_.x())*n_.y()*n_.z();
        }

        //- Wall index of a face (-1: periodic)
        label faceWall(const label face) const
        {
            return faceWall_[face];
        }

        //- Index of a wall by name (-1 if none)
        label findWall(const word& name) const;

        //- Fastest wall speed (m/s)
        scalar maxWallSpeed() const;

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
