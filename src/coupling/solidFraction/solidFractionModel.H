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
#include <cmath>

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
        //  minus sphere centre) by a sphere of radius R (lattice units):
        //  exactly 1 if the cell's farthest corner is inside, exactly 0 if
        //  its nearest point is outside, else the model's estimate
        scalar fraction(const vector& d, const scalar R) const
        {
            scalar near2 = 0, far2 = 0;
            for (direction a = 0; a < 3; ++a)
            {
                const scalar e = std::abs(d[a]);
                near2 += e > 0.5 ? sqr(e - 0.5) : 0;
                far2 += sqr(e + 0.5);
            }
            const scalar R2 = R*R;
            if (near2 >= R2)
            {
                return 0;
            }
            if (far2 <= R2)
            {
                return 1;
            }
            return clippedFraction(d, R);
        }

        //- The model's estimate clipped to [0, 1]
        scalar clippedFraction(const vector& d, const scalar R) const
        {
            const scalar g = partialFraction(d, R);
            return g < 0 ? 0 : (g > 1 ? 1 : g);
        }

        //- Fraction of a cell that the sphere surface may cut
        virtual scalar partialFraction(const vector& d, const scalar R) const = 0;

        //- The multiple of cells that planeFractions runs fastest on: a
        //  caller may pad its list to it (the padded cells' results are
        //  not used). 1 unless the model is vectorised
        virtual label batch() const
        {
            return 1;
        }

        //- clippedFraction of the n cells of a plane centred at (x[m], y[m],
        //  z) from the sphere centre, into gamma; one call per plane keeps
        //  the per-cell work in a loop the compiler can vectorise
        virtual void planeFractions
        (
            const scalar* x,
            const scalar* y,
            const label n,
            const scalar z,
            const scalar R,
            scalar* gamma
        ) const
        {
            for (label m = 0; m < n; ++m)
            {
                gamma[m] = clippedFraction(vector(x[m], y[m], z), R);
            }
        }
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace coupling
} // End namespace Foam

#endif

// ************************************************************************* //
