/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::coupling::lubricationModels::NguyenLadd

Description
    Lubrication corrections of Nguyen & Ladd (2002) for gaps h below the
    cut-offs, where the lattice no longer resolves the film (gap h floored
    at minGap):
    \verbatim
    sphere-sphere, normal:      -6 pi mu (a1 a2/(a1 + a2))^2 (1/h - 1/h_c) (U12.n) n
    sphere-sphere, tangential:  -6 pi mu a1 [8 b (2 + b + 2 b^2)/(15 (1 + b)^4)]
                                 ln(h_c/h) U_t,   b = a2/a1 (symmetrised)
    sphere-wall, normal:        -6 pi mu a^2 (1/h - 1/h_c) U_n
    sphere-wall, tangential:    -6 pi mu a (8/15) ln(h_c/h) U_t
    \endverbatim
    U12 is the velocity of sphere 1 relative to sphere 2 at the gap (with
    their rotation), n the unit vector from 1 to 2; tangential forces act
    at the gap and give torques. Pairs are found with linked cells and
    periodic images; addForces adds the pair part (addPairForces), then
    the wall part (addWallForces).

Usage
    \verbatim
    lubrication
    {
        type                NguyenLadd;
        normalCutoff        0.67;   // cells
        tangentialCutoff    0.5;    // cells
        minGap              0.01;   // cells
    }
    \endverbatim

SourceFiles
    NguyenLaddLubrication.C

\*---------------------------------------------------------------------------*/

#ifndef coupling_NguyenLaddLubrication_H
#define coupling_NguyenLaddLubrication_H

#include "lubricationModel.H"

namespace Foam
{
namespace coupling
{
namespace lubricationModels
{

class NguyenLadd
:
    public lubricationModel
{
    //- Cut-offs and floor (m)
    const scalar hcNormal_;
    const scalar hcTangential_;
    const scalar hMin_;


    // Private Member Functions

        //- Sphere-sphere forces and torques of the pairs below the
        //  cut-offs (found by linked cells)
        void addPairForces
        (
            const vectorField& x,
            const scalarField& R,
            const vectorField& v,
            const vectorField& omega,
            const vector& L,
            const FixedList<bool, 3>& periodic,
            vectorField& F,
            vectorField& T,
            const label nOwned
        ) const;

        //- Sphere-wall forces and torques, and their reaction on the walls
        void addWallForces
        (
            const vectorField& x,
            const scalarField& R,
            const vectorField& v,
            const vectorField& omega,
            const vector& L,
            const List<wall>& walls,
            vectorField& F,
            vectorField& T,
            List<vector>& wallForce,
            const label nOwned
        ) const;


public:

    TypeName("NguyenLadd");

    NguyenLadd(const dictionary& coeffs, const scalar mu, const scalar dx);

    virtual ~NguyenLadd() = default;

    //- Force on sphere 1 from the pair (1, 2), gap h, normal n from 1 to 2,
    //  U12 relative velocity at the gap (SI)
    vector pairForce
    (
        const scalar a1,
        const scalar a2,
        const scalar h,
        const vector& n,
        const vector& U12
    ) const;

    //- Force on a sphere of radius a at gap h from a wall, n towards the
    //  wall, U the sphere's velocity relative to the wall at the gap
    vector wallForce
    (
        const scalar a,
        const scalar h,
        const vector& n,
        const vector& U
    ) const;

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
    ) const;

    virtual scalar cutoff() const
    {
        return max(hcNormal_, hcTangential_);
    }

    virtual void print(Ostream& os) const;
};

} // End namespace lubricationModels
} // End namespace coupling
} // End namespace Foam

#endif

// ************************************************************************* //
