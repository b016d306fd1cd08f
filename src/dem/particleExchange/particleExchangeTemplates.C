/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "particleExchange.H"
#include "UIPstream.H"
#include "UOPstream.H"

// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class Type>
void Foam::dem::particleExchange::addToOwners
(
    UList<Type>& values,
    const label nBlocks
) const
{
    // The sizes are the ghosts' (known since the build): raw non-blocking
    // messages, as in updateGhosts, the other way
    const label n = values.size()/nBlocks;
    const label nProcs = Pstream::nProcs();
    const label start = UPstream::nRequests();
    List<List<Type>> recv(nProcs), send(nProcs);
    for (label r = 0; r < nProcs; ++r)
    {
        if (sendTo_[r].size())
        {
            recv[r].setSize(nBlocks*sendTo_[r].size());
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
        const label m = ghostSize_[r];
        if (m == 0)
        {
            continue;
        }
        List<Type>& buf = send[r];
        buf.setSize(nBlocks*m);
        for (label b = 0; b < nBlocks; ++b)
        {
            for (label k = 0; k < m; ++k)
            {
                buf[b*m + k] = values[b*n + ghostStart_[r] + k];
            }
        }
        UOPstream::write
        (
            Pstream::commsTypes::nonBlocking, r,
            reinterpret_cast<const char*>(buf.cdata()), buf.byteSize()
        );
    }
    UPstream::waitRequests(start);

    for (label r = 0; r < nProcs; ++r)
    {
        const labelList& idx = sendTo_[r];
        const label m = idx.size();
        for (label b = 0; b < nBlocks; ++b)
        {
            forAll(idx, k)
            {
                values[b*n + idx[k]] += recv[r][b*m + k];
            }
        }
    }
}


// ************************************************************************* //
