/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::coupling::ParticleImprint

Description
    The imprint of spheres on a fluid solver of precision Real (see
    particleImprint): by planes during the sweep through ImprintPlanes, or
    into the solver's lattice-wide solid fields (fixed spheres, tests).

SourceFiles
    ParticleImprint.C

\*---------------------------------------------------------------------------*/

#ifndef coupling_ParticleImprint_H
#define coupling_ParticleImprint_H

#include "particleImprint.H"
#include "ImprintPlanes.H"
#include "solidExchange.H"
#include <vector>

namespace Foam
{
namespace coupling
{

/*---------------------------------------------------------------------------*\
                       Class ParticleImprint Declaration
\*---------------------------------------------------------------------------*/

template<class Real>
class ParticleImprint
:
    public particleImprint
{
    // Private Data

        //- The solver's solid fields and forces
        lbm::solidExchange<Real>& solver_;

        //- The adapter to the sweep by planes
        ImprintPlanes<Real> planes_;

        //- Sum of the fractions per cell (padded index), for the force
        //  shares of the lattice-wide imprint
        std::vector<double> gammaSum_;


    // Private Member Functions

        //- The exchange of solver in precision Real (fatal if another)
        static lbm::solidExchange<Real>& exchange(lbm::lbmSolver& solver);

        //- Imprint every plane into the solver's lattice-wide fields
        void imprintAll();

        //- Imprint the cover into the solver's fields, or by planes
        virtual void imprintCover(const bool byPlanes);

        //- The parts' forces from the solver's lattice-wide forces
        void gather
        (
            vectorField& force,
            vectorField& torque,
            const bool accumulate
        );


public:

    // Constructors

        //- Enables the solver's solid fields
        ParticleImprint
        (
            lbm::lbmSolver& solver,
            const solidFractionModel& fraction,
            const weighting w,
            const scalar tau
        );


    // Member Functions

        virtual void forces
        (
            vectorField& force,
            vectorField& torque,
            const bool accumulate = false
        );

        virtual void sweepSeconds(double& imprinting, double& forces)
        {
            planes_.sweepSeconds(imprinting, forces);
        }
};


} // End namespace coupling
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "ParticleImprint.C"
#endif

#endif

// ************************************************************************* //
