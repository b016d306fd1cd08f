/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::coupling::solidFractionModels::planeCut

Description
    The cell cut by the sphere's tangent plane: the exact volume of a unit
    cube below a plane (closed form, inclusion-exclusion over the corners),
    the plane normal to the centre-to-cell direction at the distance
    R - |d| - 1/(12 R) from the cell centre. The last term is the mean
    sagitta of the sphere over a cell's cross-section, which corrects the
    plane's excess volume to second order in 1/R. Branch-free and about
    as cheap as one distance: the method for moving particles.

SourceFiles
    planeCutSolidFraction.C

\*---------------------------------------------------------------------------*/

#ifndef coupling_planeCutSolidFraction_H
#define coupling_planeCutSolidFraction_H

#include "solidFractionModel.H"

namespace Foam
{
namespace coupling
{
namespace solidFractionModels
{

class planeCut
:
    public solidFractionModel
{
public:

    TypeName("planeCut");

    explicit planeCut(const dictionary&)
    {}

    virtual scalar partialFraction(const vector& d, const scalar R) const;

    //- The doubles of one AVX-512 register: no cell is left to the
    //  loop's scalar remainder, where the square root and the divisions
    //  cost most
    virtual label batch() const
    {
        return 8;
    }

    //- Branch-free and vectorised over the cells
    virtual void planeFractions
    (
        const scalar* x,
        const scalar* y,
        const label n,
        const scalar z,
        const scalar R,
        scalar* gamma
    ) const;
};

} // End namespace solidFractionModels
} // End namespace coupling
} // End namespace Foam

#endif

// ************************************************************************* //
