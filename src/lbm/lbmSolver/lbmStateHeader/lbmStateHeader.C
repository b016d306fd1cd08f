/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "lbmStateHeader.H"
#include "binaryState.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::lbm::lbmStateHeader::Q() const
{
    const auto q = lattice.find('Q');
    if (q == std::string::npos || q + 1 >= lattice.size())
    {
        return 0;
    }
    label n = 0;
    for (std::size_t i = q + 1; i < lattice.size(); ++i)
    {
        if (lattice[i] < '0' || lattice[i] > '9')
        {
            return 0;
        }
        n = 10*n + (lattice[i] - '0');
    }
    return n;
}


void Foam::lbm::lbmStateHeader::write(Ostream& os) const
{
    os.writeEntry("lattice", lattice);
    os.writeEntry("precision", precision);
    os.writeEntry("cells", cells);
    if (decomposed())
    {
        os.writeEntry("blocks", blocks);
        os.writeEntry("offset", offset);
    }
    os.writeEntry("nSteps", nSteps);
    os.writeEntry("wallForces", wallForces);
}


void Foam::lbm::lbmStateHeader::read(Istream& is)
{
    lattice = binaryState::readEntry<word>(is, "lattice");
    precision = binaryState::readEntry<word>(is, "precision");
    cells = binaryState::readEntry<labelVector>(is, "cells");

    // blocks and offset only in a decomposed lattice's state
    word key;
    is >> key;
    blocks = labelVector(1, 1, 1);
    offset = labelVector(0, 0, 0);
    if (key == "blocks")
    {
        is >> blocks;
        binaryState::endStatement(is);
        offset = binaryState::readEntry<labelVector>(is, "offset");
        is >> key;
        if (!decomposed())
        {
            FatalIOErrorInFunction(is)
                << "A split " << blocks << " in a fluid state: a serial"
                << " state has no blocks entry" << exit(FatalIOError);
        }
    }
    if (key != "nSteps")
    {
        FatalIOErrorInFunction(is)
            << "Expected entry 'nSteps', found '" << key << "'"
            << exit(FatalIOError);
    }
    is >> nSteps;
    binaryState::endStatement(is);
    wallForces = binaryState::readEntry<List<vector>>(is, "wallForces");

    if (Q() < 1 || (precision != "single" && precision != "double"))
    {
        FatalIOErrorInFunction(is)
            << "Lattice " << lattice << " with precision " << precision
            << ": not a fluid state" << exit(FatalIOError);
    }
}


// ************************************************************************* //
