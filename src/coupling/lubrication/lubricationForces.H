/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::coupling::lubricationForces

Description
    The lubrication model as forces the particle module adds at every DEM
    sub-step, from that sub-step's positions and velocities: the
    lubrication force grows as 1/gap, and held over the sub-steps of a
    lattice step (as the resolved hydrodynamic force is) it overshoots
    where gaps close within the step, and dense runs blow up. Keeps the
    mean force on each wall over the sub-steps of a lattice step, for the
    plate stresses.

SourceFiles
    lubricationForces.C

\*---------------------------------------------------------------------------*/

#ifndef coupling_lubricationForces_H
#define coupling_lubricationForces_H

#include "extraForces.H"
#include "lubricationModel.H"

namespace Foam
{
namespace coupling
{

/*---------------------------------------------------------------------------*\
                      Class lubricationForces Declaration
\*---------------------------------------------------------------------------*/

class lubricationForces
:
    public dem::extraForces
{
    // Private Data

        const lubricationModel& model_;
        const vector L_;
        const FixedList<bool, 3> periodic_;
        const List<lubricationModel::wall> walls_;

        //- Sum of the forces on the walls since reset(), and the count
        List<vector> wallSum_;
        label n_;

        //- The forces on the walls of one step (kept: add() runs at every
        //  DEM sub-step)
        List<vector> wallStep_;


public:

    // Constructors

        lubricationForces
        (
            const lubricationModel& model,
            const vector& L,
            const FixedList<bool, 3>& periodic,
            const List<lubricationModel::wall>& walls
        );


    // Member Functions

        //- Start a new mean of the wall forces
        void reset();

        //- The mean force on each wall (N) since reset()
        List<vector> meanWallForce() const;


        // dem::extraForces

            virtual void add
            (
                const dem::particleCloud& cloud,
                const label nOwned,
                vectorField& f,
                vectorField& torque
            );
};


} // End namespace coupling
} // End namespace Foam

#endif

// ************************************************************************* //
