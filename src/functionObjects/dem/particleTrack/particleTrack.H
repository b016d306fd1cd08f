/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::particleTrack

Group
    grpLbmDemFunctionObjects

Description
    Position, velocity and angular velocity of chosen particles (by id, the
    index in the initial particle file) at each write, for trajectories,
    collision tests and restitution measurements.

    Output: postProcessing/<name>/<startTime>/<name>.dat with columns
    \verbatim
    # Time  <id>_x <id>_y <id>_z <id>_Ux <id>_Uy <id>_Uz
    #       <id>_omegax <id>_omegay <id>_omegaz  ...
    \endverbatim

Usage
    \verbatim
    track
    {
        type            particleTrack;
        libs            (demFunctionObjects);
        ids             (0 1);
        writeControl    timeStep;
        writeInterval   1;
    }
    \endverbatim

    \table
        Property      | Description                     | Required | Default
        type          | particleTrack                   | yes |
        libs          | (demFunctionObjects)            | yes |
        ids           | particle ids                    | yes |
        module        | the particle module             | no  | particles
        writePrecision| digits in the .dat file         | no  | 6
        log           | also print to the log           | no  | yes
    \endtable

SourceFiles
    particleTrack.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_particleTrack_H
#define functionObjects_particleTrack_H

#include "demFunctionObject.H"
#include "labelList.H"

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                         Class particleTrack Declaration
\*---------------------------------------------------------------------------*/

class particleTrack
:
    public demFunctionObject
{
    // Private Data

        labelList ids_;


    // Private Member Functions

        virtual void writeFileHeader(Ostream& os) const;

        //- Position, velocity and spin of the tracked particles
        virtual scalarList sample() const;


public:

    //- Runtime type information
    TypeName("particleTrack");


    // Constructors

        particleTrack
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~particleTrack() = default;


    // Member Functions

        virtual bool read(const dictionary& dict);

        //- Instantaneous values: nothing to accumulate
        virtual bool execute() { return true; }

        virtual bool write();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

#endif

// ************************************************************************* //
