/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "latticeDomain.H"
#include "inputChecks.H"
#include "OStringStream.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::lbm::latticeDomain::latticeDomain
(
    const boxDomain& box,
    const scalar dx
)
:
    box_(box),
    n_(Zero)
{
    const vector& L = box_.L();
    for (direction d = 0; d < 3; ++d)
    {
        const scalar cells = L[d]/dx;
        const label nd = label(cells + 0.5);
        if (nd < 1 || mag(cells - nd) > 1e-6*cells)
        {
            OStringStream os;
            os  << "L_" << boxDomain::directionNames[d] << " = " << L[d]
                << " m is not a whole number of cells of dx = " << dx
                << " m (L/dx = " << cells << ")." << nl
                << "    Use L_" << boxDomain::directionNames[d] << " = "
                << max(label(1), nd)*dx << " m, or a dx that divides it";
            inputChecks::fatal(box_.dict(), "L", os.str());
        }
        n_[d] = nd;
    }
}


Foam::lbm::latticeDomain::latticeDomain
(
    const labelVector& n,
    const FixedList<bool, 3>& periodic,
    const List<wall>& walls
)
:
    box_(vector(n), periodic, walls),
    n_(n)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::lbm::latticeDomain::minWallGap() const
{
    label gap = 0;
    for (direction d = 0; d < 3; ++d)
    {
        if (box_.faceWall(2*d) >= 0 && box_.faceWall(2*d + 1) >= 0)
        {
            gap = (gap == 0 ? n_[d] : min(gap, n_[d]));
        }
    }
    return gap;
}


void Foam::lbm::latticeDomain::print(Ostream& os, const scalar dx) const
{
    os  << "    lattice " << n_.x() << " x " << n_.y() << " x " << n_.z()
        << " = " << nCells() << " cells of dx = " << dx << " m" << nl;
    box_.print(os);
}


// ************************************************************************* //
