/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::boxDomain

Description
    The box of a case, written once in constant/boxProperties and read by
    every module that needs it (fluid, particles, packing): the box
    [0, Lx] x [0, Ly] x [0, Lz], its periodic directions, and the named
    walls on the other faces, each moving tangentially at a constant
    velocity U. Every face is either periodic (both faces of a direction
    listed in 'periodic') or a wall.

    The box owns the minimum-image rule: a separation d is brought to its
    nearest periodic image by d -= L rint(d/L) in the periodic directions,
    and left alone across walls. Hot loops copy periodicImage() into a local
    (two vectors, kept in registers) and apply it per component.

Usage
    constant/boxProperties:
    \verbatim
    L           (5.68e-4 5.68e-4 5.68e-4);  // box size (m)
    periodic    (x y);                      // periodic directions
    walls
    {
        bottom  { face zMin; U (-0.3 0 0); }    // m/s, tangential
        top     { face zMax; U (0.3 0 0); }
    }
    \endverbatim

    \table
        Property | Description                               | Required | Default
        L        | box size (m)                              | yes |
        periodic | periodic directions, of x, y, z           | no  | ()
        walls    | named walls: face (xMin .. zMax) and U (m/s,
                   tangential)                               | no  | {}
    \endtable

    The fluid needs L to be a whole number of its cells; the particles'
    contact parameters of a wall are in particlesProperties (wallContact).

SourceFiles
    boxDomain.C

\*---------------------------------------------------------------------------*/

#ifndef boxDomain_H
#define boxDomain_H

#include "dictionary.H"
#include "vector.H"
#include "FixedList.H"
#include "List.H"
#include <cmath>

namespace Foam
{

class Time;

/*---------------------------------------------------------------------------*\
                          Class boxDomain Declaration
\*---------------------------------------------------------------------------*/

class boxDomain
{
public:

    //- A flat wall on one face of the box
    struct wall
    {
        word name;

        //- Face index: 0 xMin, 1 xMax, 2 yMin, 3 yMax, 4 zMin, 5 zMax
        label face;

        //- Velocity, tangential to the face (m/s)
        vector U;

        //- Normal direction (0, 1, 2)
        label axis() const { return face/2; }

        //- +1 on a min face (the normal into the box is +e_axis), else -1
        scalar inwardSign() const { return face % 2 ? -1 : 1; }
    };


    //- The minimum-image rule as a value: L, and 1/L in the periodic
    //  directions (0 across walls, where the correction is then a no-op)
    struct periodicImage
    {
        vector L;
        vector invL;

        //- The nearest image of the separation (dx, dy, dz), in place
        inline void operator()(scalar& dx, scalar& dy, scalar& dz) const
        {
            dx -= L.x()*std::rint(dx*invL.x());
            dy -= L.y()*std::rint(dy*invL.y());
            dz -= L.z()*std::rint(dz*invL.z());
        }

        //- The nearest image of a separation
        inline vector operator()(const vector& d) const
        {
            vector r(d);
            operator()(r.x(), r.y(), r.z());
            return r;
        }
    };


    //- Face names, in face order
    static const wordList faceNames;

    //- Direction names
    static const wordList directionNames;

    //- The case file of the box, in constant/
    static const word dictName;

    //- The entries that belong to the box file, not to a module's
    static const wordList boxKeys;


private:

    // Private Data

        //- The dictionary read (file name and lines for later messages)
        dictionary dict_;

        //- Box size (m)
        vector L_;

        //- Periodic directions
        FixedList<bool, 3> periodic_;

        //- The walls
        List<wall> walls_;

        //- Wall index of each face, -1 if periodic
        FixedList<label, 6> faceWall_;

        //- The minimum-image rule
        periodicImage image_;


    // Private Member Functions

        //- Check every face is periodic or one wall, set faceWall_ and
        //  image_; errors name the entry of dictPtr if given
        void setFaces(const dictionary* dictPtr);


public:

    // Constructors

        //- Read L, periodic and walls from a dictionary
        explicit boxDomain(const dictionary& dict);

        //- From parts (tests, benchmarks, generators)
        boxDomain
        (
            const vector& L,
            const FixedList<bool, 3>& periodic,
            const List<wall>& walls
        );

        //- Read constant/boxProperties of a case. moduleDict, if given, is
        //  the input of the module asking: box entries there (from a case
        //  written before the box had its own file) are refused with the
        //  fix
        static boxDomain read
        (
            const Time& runTime,
            const dictionary* moduleDict = nullptr
        );


    // Member Functions

        //- The dictionary read (empty for a box made from parts)
        const dictionary& dict() const { return dict_; }

        const vector& L() const { return L_; }

        bool periodic(const direction d) const { return periodic_[d]; }

        const FixedList<bool, 3>& periodic() const { return periodic_; }

        const List<wall>& walls() const { return walls_; }

        scalar volume() const { return L_.x()*L_.y()*L_.z(); }

        //- Wall index of a face (-1: periodic)
        label faceWall(const label face) const { return faceWall_[face]; }

        //- Index of a wall by name (-1 if none)
        label findWall(const word& name) const;

        //- Position of a wall along its axis (0 or L)
        scalar wallPosition(const label wallI) const;

        //- Area of a wall (the product of the other two box lengths)
        scalar wallArea(const label wallI) const;

        //- The direction with walls on both faces, -1 if none (the
        //  smallest such direction if several)
        label gapDirection() const;

        //- Fastest wall speed (m/s)
        scalar maxWallSpeed() const;

        //- The minimum-image rule, to copy into hot loops
        const periodicImage& image() const { return image_; }

        //- The nearest periodic image of a separation
        vector minimumImage(const vector& d) const { return image_(d); }

        //- Wrap a position into the box along the periodic directions
        void wrap(vector& x) const;

        //- Describe the box
        void print(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
