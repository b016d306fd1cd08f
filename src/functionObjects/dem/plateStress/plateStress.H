/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::plateStress

Group
    grpLbmDemFunctionObjects

Description
    Contact stress of the particles on the walls (plates) of the particle
    module: the force of all particle-wall contacts on each wall per unit
    wall area, as the tangential traction vector and the normal stress
    (positive when the particles push on the wall). For the sheared top
    plate moving in +x, the shear stress of the packing is -t_x of that
    plate (and +t_x of the bottom one).

    The values are means over the steps executed since the last write
    (with executeControl timeStep and writeInterval N: N-step means; with
    the same control for both: the values of the step). Within a host step
    the module averages over its DEM sub-steps.

    Output: postProcessing/<name>/<startTime>/<name>.dat with columns
    \verbatim
    # Time  <wall>_tx <wall>_ty <wall>_tz <wall>_n  ...  (Pa)
    \endverbatim

Usage
    In system/controlDict:
    \verbatim
    functions
    {
        plateStress
        {
            type            plateStress;
            libs            (demFunctionObjects);
            walls           (bottom top);
            executeControl  timeStep;
            executeInterval 1;
            writeControl    timeStep;
            writeInterval   100;
        }
    }
    \endverbatim

    \table
        Property      | Description                     | Required | Default
        type          | plateStress                     | yes |
        libs          | (demFunctionObjects)            | yes |
        module        | the particle module             | no  | particles
        walls         | walls to report                 | no  | all
        writePrecision| digits in the .dat file         | no  | 6
        log           | also print to the log           | no  | yes
    \endtable

    Standard time controls apply (executeControl, writeControl, ...).

SourceFiles
    plateStress.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_plateStress_H
#define functionObjects_plateStress_H

#include "demFunctionObject.H"
#include "vector.H"

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                         Class plateStress Declaration
\*---------------------------------------------------------------------------*/

class plateStress
:
    public demFunctionObject
{
    // Private Data

        //- Walls reported (indices into the module's walls)
        labelList walls_;


    // Private Member Functions

        virtual void writeFileHeader(Ostream& os) const;

        //- t_x t_y t_z n of each wall in the current state
        virtual scalarList sample() const;


public:

    //- Runtime type information
    TypeName("plateStress");


    // Constructors

        plateStress
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~plateStress() = default;


    // Member Functions

        virtual bool read(const dictionary& dict);
        virtual bool write();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

#endif

// ************************************************************************* //
