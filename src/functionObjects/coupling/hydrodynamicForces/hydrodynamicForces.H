/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::hydrodynamicForces

Group
    grpLbmDemFunctionObjects

Description
    Hydrodynamic forces of the coupling on its particles: the sum of the
    forces and torques of the last step, the superficial fluid velocity
    (fluid velocity averaged over the box with the weight 1 - gamma of
    each cell, gamma its covered fraction), and the particles' mean
    velocity and angular velocity. With one particle (a sphere in a
    periodic array) these give its drag coefficient and torque directly.

    The values are taken when they are written (they are those of the
    step written): the superficial velocity takes a pass over the lattice,
    about the cost of a fluid step, so it is not taken between writes.

    The forces come from the collision of each step: with -postProcess
    (which reads written states and takes no step) the object warns and
    writes nothing.

    Output: postProcessing/<name>/<startTime>/<name>.dat with columns
    \verbatim
    # Time  Fx Fy Fz (N)  Tx Ty Tz (N m)  Ux Uy Uz (m/s)
    #       vx vy vz (m/s)  wx wy wz (1/s)  x y z (m, mean position)
    \endverbatim

Usage
    \verbatim
    forces
    {
        type            hydrodynamicForces;
        libs            (couplingFunctionObjects);
        writeControl    timeStep;
        writeInterval   100;
    }
    \endverbatim

    \table
        Property      | Description                     | Required | Default
        type          | hydrodynamicForces              | yes |
        libs          | (couplingFunctionObjects)       | yes |
        module        | the coupling module             | no  | coupling
        writePrecision| digits in the .dat file         | no  | 6
    \endtable

SourceFiles
    hydrodynamicForces.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_hydrodynamicForces_H
#define functionObjects_hydrodynamicForces_H

#include "moduleFunctionObject.H"
#include "writeFile.H"
#include "vector.H"

namespace Foam
{

class lbmDemCoupling;

namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                      Class hydrodynamicForces Declaration
\*---------------------------------------------------------------------------*/

class hydrodynamicForces
:
    public moduleFunctionObject<lbmDemCoupling>,
    public writeFile
{
    // Private Data

        vector force_, torque_, U_, v_, omega_, x_;

        //- Told the user once that -postProcess cannot measure forces
        bool warnedPostProcess_;


    // Private Member Functions

        //- Take the values of the present step
        void measure();


public:

    //- Runtime type information
    TypeName("hydrodynamicForces");


    // Constructors

        hydrodynamicForces
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~hydrodynamicForces() = default;


    // Member Functions

        //- Superficial fluid velocity of the coupling now (m/s)
        static vector superficialVelocity(const lbmDemCoupling& c);

        virtual bool read(const dictionary& dict);
        virtual bool execute();
        virtual bool write();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

#endif

// ************************************************************************* //
