/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::dem::demDomain

Description
    The box of the particle module: [0, Lx] x [0, Ly] x [0, Lz] (the same
    box and origin as the fluid lattice), each direction either periodic
    (minimum-image contacts, positions wrapped into the box) or bounded by
    two flat walls on its faces. A wall (plate) may move tangentially at a
    constant velocity U (the sheared top plate) and may have its own
    contact parameters: the entries of its 'contact' sub-dictionary
    override those of the particle contact model.

Usage
    In constant/particlesProperties:
    \verbatim
    L           (1e-3 1e-3 1e-3);   // box (m)
    periodic    (x y);
    walls
    {
        bottom  { face zMin; }
        top
        {
            face    zMax;
            U       (0.3 0 0);      // m/s, tangential only
            contact { mu 0.3; }     // optional overrides
        }
    }
    \endverbatim

SourceFiles
    demDomain.C

\*---------------------------------------------------------------------------*/

#ifndef demDomain_H
#define demDomain_H

#include "dictionary.H"
#include "vector.H"
#include "FixedList.H"
#include "List.H"

namespace Foam
{
namespace dem
{

/*---------------------------------------------------------------------------*\
                          Class demDomain Declaration
\*---------------------------------------------------------------------------*/

class demDomain
{
public:

    //- A flat wall on a face of the box
    struct wall
    {
        word name;

        //- Face index: 0 xMin, 1 xMax, 2 yMin, 3 yMax, 4 zMin, 5 zMax
        label face;

        //- Velocity (tangential to the face), m/s
        vector U;

        //- Contact parameters that override those of the model
        dictionary contact;

        //- Normal direction (0, 1, 2)
        label axis() const { return face/2; }

        //- +1 on a min face (the normal into the box is +e_axis), else -1
        scalar inwardSign() const { return face % 2 ? -1 : 1; }
    };

    static const wordList faceNames;
    static const wordList directionNames;


private:

    // Private Data

        vector L_;

        FixedList<bool, 3> periodic_;

        List<wall> walls_;


public:

    // Constructors

        //- Read L, periodic and walls from the particle dictionary
        explicit demDomain(const dictionary& dict);

        //- Construct from parts (tests, generators)
        demDomain
        (
            const vector& L,
            const FixedList<bool, 3>& periodic,
            const List<wall>& walls
        );


    // Member Functions

        const vector& L() const { return L_; }

        bool periodic(const direction d) const { return periodic_[d]; }

        const FixedList<bool, 3>& periodic() const { return periodic_; }

        //- 1/L in periodic directions, 0 in walled ones (minimum image
        //  d -= L*rint(d*invL) is then a no-op across walls)
        vector periodicInvL() const;

        scalar volume() const { return L_.x()*L_.y()*L_.z(); }

        const List<wall>& walls() const { return walls_; }

        //- Index of the named wall, -1 if none
        label findWall(const word& name) const;

        //- Position of a wall along its axis (0 or L)
        scalar wallPosition(const label wallI) const;

        //- Area of a wall (the product of the other two box lengths)
        scalar wallArea(const label wallI) const;

        //- Distance between the walls in their direction (-1 if none)
        scalar wallGap() const;

        //- Describe the box
        void print(Ostream& os) const;
};


} // End namespace dem
} // End namespace Foam

#endif

// ************************************************************************* //
