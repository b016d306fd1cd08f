/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::lbm::collisionModel

Description
    Run-time selected collision operator of the fluid module. A model gives
    the relaxation rates of the fused two-relaxation-time kernel: the
    symmetric rate 1/tau fixes the viscosity, the antisymmetric rate is the
    model's free parameter (BGK: equal rates).

Usage
    In constant/fluidProperties, either
    \verbatim
    collision   TRT;
    \endverbatim
    or, with coefficients,
    \verbatim
    collision
    {
        type    TRT;
        magic   0.1875;
    }
    \endverbatim

SourceFiles
    collisionModel.C

\*---------------------------------------------------------------------------*/

#ifndef collisionModel_H
#define collisionModel_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "kernelTypes.H"

namespace Foam
{
namespace lbm
{

/*---------------------------------------------------------------------------*\
                        Class collisionModel Declaration
\*---------------------------------------------------------------------------*/

class collisionModel
{
protected:

    // Protected Data

        //- The coefficients
        const dictionary coeffs_;


public:

    //- Runtime type information
    TypeName("collisionModel");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            collisionModel,
            dictionary,
            (const dictionary& coeffs),
            (coeffs)
        );


    // Constructors

        explicit collisionModel(const dictionary& coeffs);


    //- Select from the 'collision' entry of the fluid dictionary
    static autoPtr<collisionModel> New(const dictionary& fluidDict);


    //- Destructor
    virtual ~collisionModel() = default;


    // Member Functions

        //- Relaxation rates for the relaxation time tau
        virtual relaxationRates<scalar> rates(const scalar tau) const = 0;

        //- Describe the model and its parameters for relaxation time tau
        virtual void print(Ostream& os, const scalar tau) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace lbm
} // End namespace Foam

#endif

// ************************************************************************* //
