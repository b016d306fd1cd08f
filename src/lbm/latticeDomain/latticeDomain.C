/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "latticeDomain.H"
#include "inputChecks.H"
#include "OStringStream.H"

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::lbm::latticeDomain::setBlock()
{
    const labelVector& b = decomposition_.blocks();
    for (direction d = 0; d < 3; ++d)
    {
        if (b[d] > n_[d])
        {
            FatalErrorInFunction
                << "The decomposition has " << b[d] << " blocks in "
                << boxDomain::directionNames[d] << " for a lattice of "
                << n_[d] << " cells: each block needs one cell at least."
                << nl << "    Set n in system/"
                << boxDecomposition::dictName << " to at most " << n_
                << exit(FatalError);
        }
    }
    decomposition_.cells(n_, offset_, localN_);
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::lbm::latticeDomain::latticeDomain
(
    const boxDomain& box,
    const scalar dx,
    const boxDecomposition& decomposition
)
:
    box_(box),
    n_(Zero),
    decomposition_(decomposition)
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
    setBlock();
}


Foam::lbm::latticeDomain::latticeDomain
(
    const labelVector& n,
    const FixedList<bool, 3>& periodic,
    const List<wall>& walls,
    const boxDecomposition& decomposition
)
:
    box_(vector(n), periodic, walls),
    n_(n),
    decomposition_(decomposition)
{
    setBlock();
}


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
    if (decomposition_.decomposed())
    {
        const labelVector& b = decomposition_.blocks();
        os  << "    split into " << b.x() << " x " << b.y() << " x " << b.z()
            << " blocks (system/" << boxDecomposition::dictName << "),"
            << " process 0 has " << localN_.x() << " x " << localN_.y()
            << " x " << localN_.z() << " cells" << nl;
    }
    box_.print(os);
}


// ************************************************************************* //
