/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::coupling::solidFractionModels::edgeLength

Description
    The mean, over the 12 edges of the cell, of the fraction of each edge's
    length inside the sphere (each a segment-sphere intersection in closed
    form): the cheapest estimate, exact for a flat surface parallel to a
    face, a few percent off elsewhere.

SourceFiles
    edgeLengthSolidFraction.C

\*---------------------------------------------------------------------------*/

#ifndef coupling_edgeLengthSolidFraction_H
#define coupling_edgeLengthSolidFraction_H

#include "solidFractionModel.H"

namespace Foam
{
namespace coupling
{
namespace solidFractionModels
{

class edgeLength
:
    public solidFractionModel
{
public:

    TypeName("edgeLength");

    explicit edgeLength(const dictionary&)
    {}

    virtual scalar partialFraction(const vector& d, const scalar R) const;
};

} // End namespace solidFractionModels
} // End namespace coupling
} // End namespace Foam

#endif

// ************************************************************************* //
