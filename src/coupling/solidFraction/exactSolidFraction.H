/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::coupling::solidFractionModels::exact

Description
    Exact sphere-cube intersection volume: the disk-rectangle overlap area
    A(z) in closed form, integrated over z by Gauss-Legendre on the pieces
    between the heights where the disk radius meets an edge or a corner of
    the cell's face (A is smooth on each piece).

SourceFiles
    exactSolidFraction.C

\*---------------------------------------------------------------------------*/

#ifndef coupling_exactSolidFraction_H
#define coupling_exactSolidFraction_H

#include "solidFractionModel.H"

namespace Foam
{
namespace coupling
{
namespace solidFractionModels
{

class exact
:
    public solidFractionModel
{
public:

    TypeName("exact");

    explicit exact(const dictionary&)
    {}

    //- Area of the disk of radius r at the origin inside [x0,x1]x[y0,y1]
    static scalar diskRectangleArea
    (
        const scalar r,
        const scalar x0, const scalar x1,
        const scalar y0, const scalar y1
    );

    virtual scalar partialFraction(const vector& d, const scalar R) const;
};

} // End namespace solidFractionModels
} // End namespace coupling
} // End namespace Foam

#endif

// ************************************************************************* //
