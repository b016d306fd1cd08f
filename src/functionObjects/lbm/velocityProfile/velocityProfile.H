/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::velocityProfile

Group
    grpLbmDemFunctionObjects

Description
    Plane-averaged fluid velocity and density against height: the average
    over each lattice plane normal to 'direction', at the plane's cell
    centres (walls sit half a cell outside the outermost planes).

    Output at each write: postProcessing/<name>/<time>/<name>.dat with
    columns
    \verbatim
    # h (m)  Ux Uy Uz (m/s)  rho (kg/m^3)
    \endverbatim

Usage
    \verbatim
    profile
    {
        type            velocityProfile;
        libs            (lbmFunctionObjects);
        direction       z;
        writeControl    writeTime;
    }
    \endverbatim

    \table
        Property      | Description                     | Required | Default
        type          | velocityProfile                 | yes |
        libs          | (lbmFunctionObjects)         | yes |
        module        | the fluid module                | no  | fluid
        direction     | height direction: x, y or z     | no  | z
        writePrecision| digits in the .dat files        | no  | 6
    \endtable

SourceFiles
    velocityProfile.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_velocityProfile_H
#define functionObjects_velocityProfile_H

#include "moduleFunctionObject.H"
#include "writeFile.H"
#include "vectorField.H"

namespace Foam
{

class lbmFluid;

namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                       Class velocityProfile Declaration
\*---------------------------------------------------------------------------*/

class velocityProfile
:
    public moduleFunctionObject<lbmFluid>,
    public writeFile
{
    // Private Data

        //- Height direction (0, 1, 2)
        direction dir_;


public:

    //- Runtime type information
    TypeName("velocityProfile");


    // Constructors

        velocityProfile
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~velocityProfile() = default;


    // Member Functions

        //- The profile now: plane heights (m), mean velocity and density
        void profile
        (
            scalarField& h,
            vectorField& U,
            scalarField& rho
        ) const;

        virtual bool read(const dictionary& dict);
        virtual bool execute();
        virtual bool write();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

#endif

// ************************************************************************* //
