/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::bulkShearRate

Group
    grpLbmDemFunctionObjects

Description
    The shear rate the particles see in the middle of the gap, against the
    rate the plates impose. A plate stress divided by the imposed rate is a
    viscosity only where the gap shears as a whole; a jammed packing can
    instead move as one block with a plate and slide on the other, the
    shear confined to a layer at a wall. This function object says which.

    The gap is the direction with a wall on both faces, the shear direction
    e that of the plates' relative velocity, and the imposed rate
    gammaDot = |U_top - U_bottom|/H. The particles whose centre lies in the
    middle 'bulkFraction' of the gap give gammaDotBulk, the slope of the
    least-squares line of their velocity along e against their height,
    weighted by their volume, and their mean velocity along e. Columns:
    - shearRatio = gammaDotBulk/gammaDot: about 1 when the gap shears
      uniformly, near 0 when its middle moves as a plug;
    - plugVelocity = (U_bulk - (U_top + U_bottom)/2).e/|U_top - U_bottom|:
      0 for a profile symmetric about the middle, +-1/2 when the middle
      moves with the top or the bottom plate.

    Means over the steps executed since the last write. With fewer than
    two heights in the middle (no particle, or one) there is no slope:
    gammaDotBulk and shearRatio are nan (and plugVelocity too with none),
    not 0, which would read as a plug.

    Output: postProcessing/<name>/<startTime>/<name>.dat with columns
    \verbatim
    # Time  gammaDot  gammaDotBulk  shearRatio  plugVelocity  nBulk
    \endverbatim

Usage
    \verbatim
    shear
    {
        type            bulkShearRate;
        libs            (demFunctionObjects);
        bulkFraction    0.5;
        executeControl  timeStep;
        executeInterval 50;
        writeControl    timeStep;
        writeInterval   50;
    }
    \endverbatim

    \table
        Property      | Description                     | Required | Default
        type          | bulkShearRate                   | yes |
        libs          | (demFunctionObjects)            | yes |
        bulkFraction  | middle part of the gap sampled, (0, 1] | no | 0.5
        module        | the particle module             | no  | particles
        writePrecision| digits in the .dat file         | no  | 6
        log           | also print to the log           | no  | yes
    \endtable

    The box needs walls on both faces of one direction, moving relative to
    each other; otherwise the case is refused with the box dictionary named.

SourceFiles
    bulkShearRate.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_bulkShearRate_H
#define functionObjects_bulkShearRate_H

#include "demFunctionObject.H"
#include "vector.H"

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                        Class bulkShearRate Declaration
\*---------------------------------------------------------------------------*/

class bulkShearRate
:
    public demFunctionObject
{
    // Private Data

        //- Middle part of the gap sampled
        scalar bulkFraction_;

        //- Gap direction, shear direction, plate velocities
        label gap_;
        vector e_;
        vector Ubottom_;
        vector Utop_;


    // Private Member Functions

        virtual void writeFileHeader(Ostream& os) const;

        //- gammaDot, gammaDotBulk, shearRatio, plugVelocity, nBulk now
        virtual scalarList sample() const;


public:

    //- Runtime type information
    TypeName("bulkShearRate");


    // Constructors

        bulkShearRate
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~bulkShearRate() = default;


    // Member Functions

        virtual bool read(const dictionary& dict);

        virtual bool write();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

#endif

// ************************************************************************* //
