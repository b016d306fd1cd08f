/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::wallStress

Group
    grpLbmDemFunctionObjects

Description
    Stress on the walls of the lattice-Boltzmann fluid: the force the fluid
    exerts on each named wall in a step, from the momentum exchange of the
    bounce-back links, per unit wall area. Written as the tangential
    traction vector and the normal stress (positive when the fluid pushes
    on the wall; relative to the reference pressure rho c_s^2).

    In laminar plane Couette flow between walls a distance H apart, moving
    at relative speed U, the tangential stress is rho nu U/H.

    Output: postProcessing/<name>/<startTime>/<name>.dat with columns
    \verbatim
    # Time  <wall>_tx <wall>_ty <wall>_tz <wall>_n  ...  (Pa)
    \endverbatim

Usage
    In system/controlDict:
    \verbatim
    functions
    {
        wallStress
        {
            type            wallStress;
            libs            (lbmFunctionObjects);
            walls           (top bottom);
            writeControl    timeStep;
            writeInterval   10;
        }
    }
    \endverbatim

    \table
        Property      | Description                     | Required | Default
        type          | wallStress                      | yes |
        libs          | (lbmFunctionObjects)         | yes |
        module        | the fluid module                | no  | fluid
        walls         | walls to report                 | no  | all
        writePrecision| digits in the .dat file         | no  | 6
        log           | also print to the log           | no  | yes
    \endtable

    Standard time controls apply (executeControl, writeControl, ...).

SourceFiles
    wallStress.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_wallStress_H
#define functionObjects_wallStress_H

#include "moduleFunctionObject.H"
#include "writeFile.H"
#include "vector.H"

namespace Foam
{

class lbmFluid;

namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                         Class wallStress Declaration
\*---------------------------------------------------------------------------*/

class wallStress
:
    public moduleFunctionObject<lbmFluid>,
    public writeFile
{
    // Private Data

        //- Walls reported (indices into the fluid's walls)
        labelList walls_;

        //- Tangential traction and normal stress of each wall (Pa)
        List<vector> tangential_;
        scalarList normal_;


    // Private Member Functions

        void writeFileHeader(Ostream& os) const;


public:

    //- Runtime type information
    TypeName("wallStress");


    // Constructors

        wallStress
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~wallStress() = default;


    // Member Functions

        //- Tangential traction of a wall listed in 'walls' (Pa)
        const List<vector>& tangential() const { return tangential_; }

        //- Normal stress of the walls listed (Pa)
        const scalarList& normal() const { return normal_; }

        virtual bool read(const dictionary& dict);
        virtual bool execute();
        virtual bool write();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

#endif

// ************************************************************************* //
