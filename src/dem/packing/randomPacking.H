/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::dem::randomPacking

Description
    Random packing of polydisperse spheres (D uniform in [alpha Dmax, Dmax])
    in the box of a boxDomain (periodic directions and walls), at a requested
    solid fraction phi, reproducible from a seed.

    Method: draw diameters until their volume is closest to phi V (so phi is
    met to within one particle); place the centres uniformly at random at a
    reduced size (phi ~ 0.3, where overlaps are few and shallow); then grow
    the spheres in stages to full size, removing overlaps after each stage by
    minimising the harmonic overlap energy sum(delta^2)/2 (pairs and walls)
    with FIRE (Bitzek et al. 2006). The last stage runs until the largest
    overlap is below maxOverlap D (D of the smaller sphere of the pair).
    The energy minimum is overlap-free below the jamming fraction (about
    0.64 for these spheres in the bulk, less with walls near); above it the
    minimisation stalls and generate() returns false.

SourceFiles
    randomPacking.C

\*---------------------------------------------------------------------------*/

#ifndef randomPacking_H
#define randomPacking_H

#include "particleCloud.H"
#include "boxDomain.H"

namespace Foam
{
namespace dem
{

/*---------------------------------------------------------------------------*\
                        Class randomPacking Declaration
\*---------------------------------------------------------------------------*/

class randomPacking
{
public:

    struct settings
    {
        scalar Dmax = 0;
        scalar alpha = 0.8;
        scalar phi = 0.5;
        label seed = 1;
        scalar maxOverlap = 1e-3;
        label maxIterations = 200000;
        label stages = 8;
    };

    struct result
    {
        bool converged = false;
        label nParticles = 0;
        scalar phi = 0;
        scalar maxOverlap = 0;
        label iterations = 0;
        scalar seconds = 0;
    };

    //- The densest packing of equal spheres (FCC), an upper bound
    static constexpr scalar phiClosePacked = 0.7405;


private:

    const boxDomain& domain_;
    const settings s_;

    //- Largest overlap ratio and overlap forces for the current radii
    scalar overlapForces
    (
        const particleCloud& cloud,
        const class neighbourList& list,
        vectorField& F
    ) const;

    //- FIRE minimisation until the largest overlap is below tol
    label minimise
    (
        particleCloud& cloud,
        class neighbourList& list,
        const scalar tol,
        const label maxIter,
        scalar& maxOv
    ) const;


public:

    randomPacking(const boxDomain& domain, const settings& s);

    //- Mean volume of a sphere of the distribution
    static scalar meanVolume(const scalar Dmax, const scalar alpha);

    //- Generate the packing (ids 0..N-1, radii, positions; zero velocity)
    result generate(particleCloud& cloud) const;
};


} // End namespace dem
} // End namespace Foam

#endif

// ************************************************************************* //
