/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "particleExchange.H"
#include "UIPstream.H"
#include "UOPstream.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Type>
void Foam::dem::particleExchange::addToOwners(UList<Type>& values) const
{
    // The sizes are the ghosts' (known since the build): raw non-blocking
    // messages, as in updateGhosts, the other way
    const label nProcs = Pstream::nProcs();
    const label start = UPstream::nRequests();
    List<List<Type>> recv(nProcs);
    for (label r = 0; r < nProcs; ++r)
    {
        if (sendTo_[r].size())
        {
            recv[r].setSize(sendTo_[r].size());
            UIPstream::read
            (
                Pstream::commsTypes::nonBlocking, r,
                reinterpret_cast<char*>(recv[r].data()),
                recv[r].byteSize()
            );
        }
    }
    for (label r = 0; r < nProcs; ++r)
    {
        if (ghostSize_[r] > 0)
        {
            UOPstream::write
            (
                Pstream::commsTypes::nonBlocking, r,
                reinterpret_cast<const char*>(&values[ghostStart_[r]]),
                ghostSize_[r]*sizeof(Type)
            );
        }
    }
    UPstream::waitRequests(start);

    for (label r = 0; r < nProcs; ++r)
    {
        const labelList& idx = sendTo_[r];
        forAll(idx, k)
        {
            values[idx[k]] += recv[r][k];
        }
    }
}


// ************************************************************************* //
