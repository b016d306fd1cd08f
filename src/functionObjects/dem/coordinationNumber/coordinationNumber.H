/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::coordinationNumber

Group
    grpLbmDemFunctionObjects

Description
    Coordination number of the particles: Z = 2 C/N, C the touching
    particle pairs (overlap > 0, periodic images included) and N the
    particles; Z_wall = (2 C + C_w)/N also counts the C_w particle-wall
    contacts; x0 is the fraction of particles with no contact at all.

    Means over the steps executed since the last write.

    Output: postProcessing/<name>/<startTime>/<name>.dat with columns
    \verbatim
    # Time  Z  Z_wall  pairContacts  wallContacts  x0
    \endverbatim

Usage
    \verbatim
    coordination
    {
        type            coordinationNumber;
        libs            (demFunctionObjects);
        writeControl    timeStep;
        writeInterval   100;
    }
    \endverbatim

    \table
        Property      | Description                     | Required | Default
        type          | coordinationNumber              | yes |
        libs          | (demFunctionObjects)            | yes |
        module        | the particle module             | no  | particles
        writePrecision| digits in the .dat file         | no  | 6
        log           | also print to the log           | no  | yes
    \endtable

SourceFiles
    coordinationNumber.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_coordinationNumber_H
#define functionObjects_coordinationNumber_H

#include "demFunctionObject.H"

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                      Class coordinationNumber Declaration
\*---------------------------------------------------------------------------*/

class coordinationNumber
:
    public demFunctionObject
{
    // Private Member Functions

        virtual void writeFileHeader(Ostream& os) const;

        //- Z, Z_wall, C, C_w, x0 of the current state
        virtual scalarList sample() const;


public:

    //- Runtime type information
    TypeName("coordinationNumber");


    // Constructors

        coordinationNumber
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~coordinationNumber() = default;


    // Member Functions

        virtual bool write();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

#endif

// ************************************************************************* //
