/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::lbm::stabilityGuard

Description
    The stability envelope of the fluid module, checked before the first
    step. A set-up outside it is refused with a FatalIOError that names the
    key that fixed the time step, its value, the limit and a value that
    works (or, when no time step can satisfy both limits, the cell size that
    would).

    Limits (lattice units):
    \table
        Quantity | Limit  | Why
        tau      | > 0.505 | viscosity c_s^2 (tau - 1/2) > 0 with a margin:
                             BGK and TRT lose stability as tau -> 1/2
        Ma       | <= 0.3 | compressibility error ~ Ma^2 (9 %); equilibria
                            turn negative near Ma = 0.7
        Ma       | > 0.1  | warning only: error above ~1 %
        rho      | > 0    | the initial density
    \endtable
    Ma is that of the fastest boundary, or of the Poiseuille centre-line
    speed estimated from a body force.

SourceFiles
    stabilityGuard.C

\*---------------------------------------------------------------------------*/

#ifndef stabilityGuard_H
#define stabilityGuard_H

#include "latticeUnits.H"
#include "string.H"

namespace Foam
{
namespace lbm
{

/*---------------------------------------------------------------------------*\
                        Class stabilityGuard Declaration
\*---------------------------------------------------------------------------*/

class stabilityGuard
{
public:

    // Limits

        static constexpr scalar tauMin = 0.505;
        static constexpr scalar MaMax = 0.3;
        static constexpr scalar MaWarn = 0.1;


    // Static Member Functions

        //- The reason a set-up is outside the envelope, with a value that
        //  works; empty if it is inside
        static string diagnose
        (
            const latticeUnits& units,
            const scalar Uref
        );

        //- FatalIOError (on dict) if outside the envelope; warn above MaWarn
        static void check
        (
            const latticeUnits& units,
            const scalar Uref,
            const dictionary& dict
        );
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace lbm
} // End namespace Foam

#endif

// ************************************************************************* //
