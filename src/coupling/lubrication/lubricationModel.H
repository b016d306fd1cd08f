/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::coupling::lubricationModel

Description
    Run-time selected correction for the lubrication forces that the lattice
    cannot resolve in gaps below about a cell: pair forces between close
    spheres and between spheres and walls, added to the hydrodynamic forces.
    Off unless selected, and then nothing is computed.

Usage
    In constant/couplingProperties:
    \verbatim
    lubrication
    {
        type            NguyenLadd;
        normalCutoff    0.67;       // h_c for normal forces (cells)
        tangentialCutoff 0.5;       // h_c for tangential forces (cells)
        minGap          0.01;       // floor of the gap (cells)
    }
    \endverbatim
    or \c lubrication none; (the default).

SourceFiles
    lubricationModel.C

\*---------------------------------------------------------------------------*/

#ifndef coupling_lubricationModel_H
#define coupling_lubricationModel_H

#include "dictionary.H"
#include "vectorField.H"
#include "scalarField.H"
#include "FixedList.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

namespace Foam
{
namespace coupling
{

/*---------------------------------------------------------------------------*\
                      Class lubricationModel Declaration
\*---------------------------------------------------------------------------*/

class lubricationModel
{
public:

    //- A wall of the box
    struct wall
    {
        label face;     //!< 0..5 = xMin .. zMax
        vector U;       //!< velocity (m/s)
    };


protected:

    //- Dynamic viscosity (Pa s) and cell size (m)
    const scalar mu_;
    const scalar dx_;


public:

    //- Runtime type information
    TypeName("lubricationModel");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            lubricationModel,
            dictionary,
            (const dictionary& coeffs, const scalar mu, const scalar dx),
            (coeffs, mu, dx)
        );


    // Constructors

        lubricationModel(const scalar mu, const scalar dx)
        :
            mu_(mu),
            dx_(dx)
        {}


    //- Select from the 'lubrication' entry; null for none (the default)
    static autoPtr<lubricationModel> New
    (
        const dictionary& dict,
        const scalar mu,
        const scalar dx
    );


    //- Destructor
    virtual ~lubricationModel() = default;


    // Member Functions

        //- Add the lubrication forces and torques (N, N m) on the spheres
        //  to F and T, and the forces on the walls to wallForce; SI units.
        //  The spheres from nOwned on are ghost copies of other processes'
        //  (particles split): pairs of two ghosts and ghosts' walls are
        //  left to their owners
        virtual void addForces
        (
            const vectorField& x,
            const scalarField& R,
            const vectorField& v,
            const vectorField& omega,
            const vector& L,
            const FixedList<bool, 3>& periodic,
            const List<wall>& walls,
            vectorField& F,
            vectorField& T,
            List<vector>& wallForce,
            const label nOwned
        ) const = 0;

        //- The largest gap with a force (m)
        virtual scalar cutoff() const = 0;

        //- Describe the model
        virtual void print(Ostream& os) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace coupling
} // End namespace Foam

#endif

// ************************************************************************* //
