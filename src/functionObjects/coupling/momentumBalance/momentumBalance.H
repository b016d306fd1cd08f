/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::momentumBalance

Group
    grpLbmDemFunctionObjects

Description
    Linear momentum of the fluid (sum of rho u dx^3 over the lattice, the
    fluid inside partially saturated cells included), of the particles
    (sum of m v) and their sum, with the momentum the spheres gave in the
    last step to the fluid slaved to them, which returns with the next
    step's force (the coupling's outstandingMomentum; zero with slavedFluid
    lagged). In a periodic box without walls or body force the total is
    conserved: the coupling moves momentum between the two, it does not
    make any.

    The momenta are taken when they are written (those of the step
    written): the fluid's takes a pass over the lattice.

    Output: postProcessing/<name>/<startTime>/<name>.dat with columns
    \verbatim
    # Time  fluid_x fluid_y fluid_z  particles_x .. _z  total_x .. _z (kg m/s)
    \endverbatim

Usage
    \verbatim
    momentum
    {
        type            momentumBalance;
        libs            (couplingFunctionObjects);
        writeControl    timeStep;
        writeInterval   10;
    }
    \endverbatim

    \table
        Property      | Description                     | Required | Default
        type          | momentumBalance                 | yes |
        libs          | (couplingFunctionObjects)       | yes |
        module        | the coupling module             | no  | coupling
        writePrecision| digits in the .dat file         | no  | 6
    \endtable

SourceFiles
    momentumBalance.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_momentumBalance_H
#define functionObjects_momentumBalance_H

#include "moduleFunctionObject.H"
#include "writeFile.H"
#include "vector.H"

namespace Foam
{

class lbmDemCoupling;

namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                       Class momentumBalance Declaration
\*---------------------------------------------------------------------------*/

class momentumBalance
:
    public moduleFunctionObject<lbmDemCoupling>,
    public writeFile
{
    // Private Data

        vector fluid_, particles_;


public:

    //- Runtime type information
    TypeName("momentumBalance");


    // Constructors

        momentumBalance
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~momentumBalance() = default;


    // Member Functions

        virtual bool read(const dictionary& dict);
        virtual bool execute();
        virtual bool write();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

#endif

// ************************************************************************* //
