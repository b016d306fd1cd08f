/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::coupling::solidFractionModels::subSampled

Description
    Fraction of n^3 evenly spaced sample points of the cell inside the
    sphere.

Usage
    \verbatim
    solidFraction       subSampled;
    subSampledCoeffs    { n 4; }    // samples per direction, 1..64
    \endverbatim

SourceFiles
    subSampledSolidFraction.C

\*---------------------------------------------------------------------------*/

#ifndef coupling_subSampledSolidFraction_H
#define coupling_subSampledSolidFraction_H

#include "solidFractionModel.H"

namespace Foam
{
namespace coupling
{
namespace solidFractionModels
{

class subSampled
:
    public solidFractionModel
{
    //- Samples per direction
    const label n_;

public:

    TypeName("subSampled");

    explicit subSampled(const dictionary& coeffs);

    label n() const { return n_; }

    virtual scalar partialFraction(const vector& d, const scalar R) const;
};

} // End namespace solidFractionModels
} // End namespace coupling
} // End namespace Foam

#endif

// ************************************************************************* //
