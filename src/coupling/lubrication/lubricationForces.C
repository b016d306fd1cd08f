/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "lubricationForces.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::coupling::lubricationForces::lubricationForces
(
    const lubricationModel& model,
    const vector& L,
    const FixedList<bool, 3>& periodic,
    const List<lubricationModel::wall>& walls
)
:
    model_(model),
    L_(L),
    periodic_(periodic),
    walls_(walls),
    wallSum_(walls.size(), Zero),
    n_(0),
    wallStep_(walls.size(), Zero)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::coupling::lubricationForces::reset()
{
    wallSum_ = Zero;
    n_ = 0;
}


Foam::List<Foam::vector>
Foam::coupling::lubricationForces::meanWallForce() const
{
    List<vector> mean(wallSum_);
    if (n_ > 0)
    {
        for (vector& w : mean)
        {
            w /= n_;
        }
    }
    return mean;
}


void Foam::coupling::lubricationForces::add
(
    const dem::particleCloud& cloud,
    const label nOwned,
    vectorField& f,
    vectorField& torque
)
{
    wallStep_ = Zero;
    model_.addForces
    (
        cloud.x, cloud.radius, cloud.v, cloud.omega, L_, periodic_, walls_,
        f, torque, wallStep_, nOwned
    );
    forAll(wallSum_, wi)
    {
        wallSum_[wi] += wallStep_[wi];
    }
    ++n_;
}


// ************************************************************************* //
