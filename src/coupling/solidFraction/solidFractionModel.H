/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::coupling::solidFractionModel

Description
    Run-time selected method for the fraction gamma of a lattice cell (unit
    cube, lattice units) covered by a sphere:
    - exact:      the intersection volume, integrated in z with the closed
                  form of the disk-rectangle overlap area (round-off level)
    - subSampled: the fraction of n^3 sample points inside (error ~ 1/n^2
                  per cell for the smooth part; n settable)
    - edgeLength: the mean fraction of the 12 cell edges inside (cheap,
                  but a few percent off per cell)
    - planeCut:   the cell below the sphere's tangent plane, with a
                  curvature correction (closed form; cell error ~1e-3, as
                  cheap as edgeLength): the default
    Cells whose centre is farther than R + sqrt(3)/2 are empty, nearer than
    R - sqrt(3)/2 full, for every method.

Usage
    In constant/couplingProperties:
    \verbatim
    solidFraction   planeCut;       // planeCut | exact | subSampled | edgeLength
    subSampledCoeffs { n 4; }       // for subSampled
    \endverbatim

SourceFiles
    solidFractionModel.C

\*---------------------------------------------------------------------------*/

#ifndef coupling_solidFractionModel_H
#define coupling_solidFractionModel_H

#include "dictionary.H"
#include "vector.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"

namespace Foam
{
namespace coupling
{

/*---------------------------------------------------------------------------*\
                     Class solidFractionModel Declaration
\*---------------------------------------------------------------------------*/

class solidFractionModel
{
public:

    //- Runtime type information
    TypeName("solidFractionModel");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            solidFractionModel,
            dictionary,
            (const dictionary& coeffs),
            (coeffs)
        );


    // Constructors

        solidFractionModel() = default;


    //- Select from the 'solidFraction' entry of dict (default planeCut)
    static autoPtr<solidFractionModel> New(const dictionary& dict);


    //- Destructor
    virtual ~solidFractionModel() = default;


    // Member Functions

        //- Covered fraction of the unit cell centred at d (cell centre
        //  minus sphere centre) by a sphere of radius R (lattice units)
        scalar fraction(const vector& d, const scalar R) const
        {
            const scalar r2 = magSqr(d);
            const scalar h = 0.8660254037844386;    // sqrt(3)/2
            if (r2 >= sqr(R + h))
            {
                return 0;
            }
            if (R > h && r2 <= sqr(R - h))
            {
                return 1;
            }
            return partialFraction(d, R);
        }

        //- Fraction of a cell that the sphere surface may cut
        virtual scalar partialFraction(const vector& d, const scalar R) const = 0;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace coupling
} // End namespace Foam

#endif

// ************************************************************************* //
