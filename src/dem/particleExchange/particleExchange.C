/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "particleExchange.H"
#include "PstreamBuffers.H"
#include "UIPstream.H"
#include "UOPstream.H"
#include "PstreamReduceOps.H"
#include "UIndirectList.H"
#include "Map.H"
#include "binaryState.H"
#include <type_traits>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

Foam::label Foam::dem::particleExchange::blockAlong
(
    const direction d,
    const scalar c
) const
{
    const scalarList& b = bounds_[d];
    label k = 0;
    while (k < b.size() - 2 && c >= b[k + 1])
    {
        ++k;
    }
    return k;
}


Foam::scalar Foam::dem::particleExchange::distanceAlong
(
    const direction d,
    const scalar c,
    const label b
) const
{
    const scalar lo = bounds_[d][b];
    const scalar hi = bounds_[d][b + 1];
    auto dist = [&](const scalar y)
    {
        return y < lo ? lo - y : (y > hi ? y - hi : scalar(0));
    };
    scalar s = dist(c);
    if (periodic_[d])
    {
        s = min(s, min(dist(c - L_[d]), dist(c + L_[d])));
    }
    return s;
}


void Foam::dem::particleExchange::pack
(
    Ostream& os,
    const particleCloud& cloud,
    const List<vectorField>& wallHistory,
    const labelUList& idx
)
{
    cloud.forEachArray
    (
        [&](const auto& a)
        {
            typedef typename std::decay_t<decltype(a)>::value_type T;
            os << List<T>(UIndirectList<T>(a, idx));
        }
    );
    os << label(wallHistory.size());
    for (const vectorField& h : wallHistory)
    {
        os << List<vector>(UIndirectList<vector>(h, idx));
    }
}


void Foam::dem::particleExchange::unpack
(
    Istream& is,
    particleCloud& cloud,
    List<vectorField>& wallHistory
)
{
    const label n0 = cloud.size();
    cloud.forEachArray
    (
        [&](auto& a)
        {
            typedef typename std::decay_t<decltype(a)>::value_type T;
            List<T> in(is);
            a.setSize(n0 + in.size());
            forAll(in, k)
            {
                a[n0 + k] = in[k];
            }
        }
    );
    const label nWalls = readLabel(is);
    forAll(wallHistory, wi)
    {
        vectorField& h = wallHistory[wi];
        h.setSize(cloud.size(), Zero);
        if (wi < nWalls)
        {
            List<vector> in(is);
            forAll(in, k)
            {
                h[n0 + k] = in[k];
            }
        }
    }
}


void Foam::dem::particleExchange::keepOnly
(
    particleCloud& cloud,
    List<vectorField>& wallHistory,
    const labelUList& idx
)
{
    cloud.reorder(idx);
    for (vectorField& h : wallHistory)
    {
        h = vectorField(UIndirectList<vector>(h, idx));
    }
    nOwned_ = cloud.size();
    for (labelList& s : sendTo_)
    {
        s.clear();
    }
    ghostStart_ = 0;
    ghostSize_ = 0;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::dem::particleExchange::particleExchange
(
    const boxDomain& domain,
    const boxDecomposition& decomposition
)
:
    decomposition_(decomposition),
    L_(domain.L()),
    bounds_(3),
    sendTo_(Pstream::nProcs()),
    ghostStart_(Pstream::nProcs(), 0),
    ghostSize_(Pstream::nProcs(), 0),
    nOwned_(0)
{
    for (direction d = 0; d < 3; ++d)
    {
        periodic_[d] = domain.periodic(d);
        const label nb = decomposition_.blocks()[d];
        bounds_[d].setSize(nb + 1);
        forAll(bounds_[d], k)
        {
            bounds_[d][k] = L_[d]*k/nb;
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::dem::particleExchange::ownerOf(const vector& x) const
{
    return decomposition_.rankOf
    (
        labelVector(blockAlong(0, x.x()), blockAlong(1, x.y()), blockAlong(2, x.z()))
    );
}


void Foam::dem::particleExchange::keepOwned
(
    particleCloud& cloud,
    List<vectorField>& wallHistory
)
{
    const label me = decomposition_.rank();
    DynamicList<label> own(cloud.size()/decomposition_.nBlocks() + 1);
    forAll(cloud.x, i)
    {
        if (ownerOf(cloud.x[i]) == me)
        {
            own.append(i);
        }
    }
    keepOnly(cloud, wallHistory, own);
}


void Foam::dem::particleExchange::migrate
(
    particleCloud& cloud,
    List<vectorField>& wallHistory,
    pairHistories& byId
)
{
    const label me = decomposition_.rank();
    const label nProcs = Pstream::nProcs();

    // Who leaves for where
    DynamicList<label> stay(nOwned_);
    List<DynamicList<label>> leave(nProcs);
    Map<label> destOfId;
    for (label i = 0; i < nOwned_; ++i)
    {
        const label r = ownerOf(cloud.x[i]);
        if (r == me)
        {
            stay.append(i);
        }
        else
        {
            leave[r].append(i);
            destOfId.insert(cloud.id[i], r);
        }
    }

    // The pair histories that go with them
    List<DynamicList<label>> recA(nProcs), recB(nProcs);
    List<DynamicList<vector>> recH(nProcs);
    if (destOfId.size())
    {
        for (const auto& rec : byId)
        {
            const label a(rec.first & 0xffffffffu);
            const label b(rec.first >> 32);
            const label ra = destOfId.lookup(a, -1);
            const label rb = destOfId.lookup(b, -1);
            for (const label r : {ra, (rb != ra ? rb : label(-1))})
            {
                if (r >= 0)
                {
                    recA[r].append(a);
                    recB[r].append(b);
                    recH[r].append(rec.second);
                }
            }
        }
    }

    PstreamBuffers bufs(Pstream::commsTypes::nonBlocking);
    for (label r = 0; r < nProcs; ++r)
    {
        if (leave[r].size())
        {
            UOPstream os(r, bufs);
            pack(os, cloud, wallHistory, leave[r]);
            os  << labelList(recA[r]) << labelList(recB[r])
                << List<vector>(recH[r]);
        }
    }
    labelList recvSizes;
    bufs.finishedSends(recvSizes);

    // The staying ones first (ghosts dropped), then the arrivals in rank
    // order
    keepOnly(cloud, wallHistory, stay);
    for (label r = 0; r < nProcs; ++r)
    {
        if (r != me && recvSizes[r] > 0)
        {
            UIPstream is(r, bufs);
            unpack(is, cloud, wallHistory);
            const labelList a(is), b(is);
            const List<vector> h(is);
            forAll(a, k)
            {
                byId[pairKey(a[k], b[k])] = h[k];
            }
        }
    }
    nOwned_ = cloud.size();
}


void Foam::dem::particleExchange::makeGhosts
(
    particleCloud& cloud,
    List<vectorField>& wallHistory,
    const scalar cut
)
{
    const label me = decomposition_.rank();
    const label nProcs = Pstream::nProcs();
    const labelVector& nb = decomposition_.blocks();

    // The processes whose blocks lie within cut of each own particle
    List<DynamicList<label>> send(nProcs);
    labelList near[3];
    scalarList nearDist[3];
    for (label i = 0; i < nOwned_; ++i)
    {
        const vector& x = cloud.x[i];
        for (direction d = 0; d < 3; ++d)
        {
            DynamicList<label> bs(nb[d]);
            DynamicList<scalar> ds(nb[d]);
            for (label b = 0; b < nb[d]; ++b)
            {
                const scalar s = distanceAlong(d, x[d], b);
                if (s < cut)
                {
                    bs.append(b);
                    ds.append(s);
                }
            }
            near[d].transfer(bs);
            nearDist[d].transfer(ds);
        }
        forAll(near[2], c)
        forAll(near[1], b)
        forAll(near[0], a)
        {
            const scalar d2 =
                sqr(nearDist[0][a]) + sqr(nearDist[1][b]) + sqr(nearDist[2][c]);
            const label r = decomposition_.rankOf
            (
                labelVector(near[0][a], near[1][b], near[2][c])
            );
            if (r != me && d2 < sqr(cut))
            {
                send[r].append(i);
            }
        }
    }

    for (label r = 0; r < nProcs; ++r)
    {
        sendTo_[r].transfer(send[r]);
    }
    sendGhosts(cloud, wallHistory);
}


void Foam::dem::particleExchange::sendGhosts
(
    particleCloud& cloud,
    List<vectorField>& wallHistory
)
{
    const label me = decomposition_.rank();
    const label nProcs = Pstream::nProcs();
    PstreamBuffers bufs(Pstream::commsTypes::nonBlocking);
    const List<vectorField> noWalls;
    for (label r = 0; r < nProcs; ++r)
    {
        if (sendTo_[r].size())
        {
            UOPstream os(r, bufs);
            pack(os, cloud, noWalls, sendTo_[r]);
        }
    }
    labelList recvSizes;
    bufs.finishedSends(recvSizes);

    for (label r = 0; r < nProcs; ++r)
    {
        ghostStart_[r] = cloud.size();
        if (r != me && recvSizes[r] > 0)
        {
            UIPstream is(r, bufs);
            unpack(is, cloud, wallHistory);
        }
        ghostSize_[r] = cloud.size() - ghostStart_[r];
    }
    for (vectorField& h : wallHistory)
    {
        h.setSize(cloud.size(), Zero);
    }
}


void Foam::dem::particleExchange::write(Ostream& os) const
{
    os.writeEntry("blocks", decomposition_.blocks());
    os.writeEntry("nProcs", label(Pstream::nProcs()));
    os.writeEntry("nOwned", nOwned_);
    os.writeEntry("sendTo", sendTo_);
}


void Foam::dem::particleExchange::restore(Istream& is, particleCloud& cloud)
{
    using namespace binaryState;
    const labelVector blocks(readEntry<labelVector>(is, "blocks"));
    const label nProcs = readEntry<label>(is, "nProcs");
    if (blocks != decomposition_.blocks() || nProcs != Pstream::nProcs())
    {
        FatalIOErrorInFunction(is)
            << "The saved particles are split into " << blocks << " blocks on "
            << nProcs << " processes; this run has " << decomposition_.blocks()
            << " on " << Pstream::nProcs() << nl
            << "    Continue with the saved decomposition, or reconstruct the"
            << " state (decomposeState -reconstruct) and decompose it again"
            << exit(FatalIOError);
    }
    nOwned_ = readEntry<label>(is, "nOwned");
    if (nOwned_ != cloud.size())
    {
        FatalIOErrorInFunction(is)
            << "The saved split has " << nOwned_ << " own particles; the"
            << " particle state beside it has " << cloud.size()
            << exit(FatalIOError);
    }
    sendTo_ = readEntry<labelListList>(is, "sendTo");
    if (sendTo_.size() != nProcs)
    {
        FatalIOErrorInFunction(is)
            << "The saved split lists " << sendTo_.size() << " processes, not "
            << nProcs << exit(FatalIOError);
    }
    for (const labelList& idx : sendTo_)
    {
        for (const label i : idx)
        {
            if (i < 0 || i >= nOwned_)
            {
                FatalIOErrorInFunction(is)
                    << "The saved split sends particle " << i << " of "
                    << nOwned_ << exit(FatalIOError);
            }
        }
    }
    List<vectorField> none;
    sendGhosts(cloud, none);
}


void Foam::dem::particleExchange::updateGhosts(particleCloud& cloud) const
{
    // Sizes known since the build: raw non-blocking messages of 9 values
    // per particle (position, velocity, angular velocity), no size
    // exchange
    const label nProcs = Pstream::nProcs();
    const label start = UPstream::nRequests();
    List<scalarList> recv(nProcs), send(nProcs);
    for (label r = 0; r < nProcs; ++r)
    {
        if (ghostSize_[r] > 0)
        {
            recv[r].setSize(9*ghostSize_[r]);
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
        const labelList& idx = sendTo_[r];
        if (idx.empty())
        {
            continue;
        }
        scalarList& buf = send[r];
        buf.setSize(9*idx.size());
        forAll(idx, k)
        {
            const label i = idx[k];
            for (direction d = 0; d < 3; ++d)
            {
                buf[9*k + d] = cloud.x[i][d];
                buf[9*k + 3 + d] = cloud.v[i][d];
                buf[9*k + 6 + d] = cloud.omega[i][d];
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
        const scalarList& buf = recv[r];
        const label g0 = ghostStart_[r];
        for (label k = 0; k < ghostSize_[r]; ++k)
        {
            for (direction d = 0; d < 3; ++d)
            {
                cloud.x[g0 + k][d] = buf[9*k + d];
                cloud.v[g0 + k][d] = buf[9*k + 3 + d];
                cloud.omega[g0 + k][d] = buf[9*k + 6 + d];
            }
        }
    }
}


void Foam::dem::particleExchange::print
(
    Ostream& os,
    const particleCloud& cloud
) const
{
    label ownMin = nOwned_, ownMax = nOwned_;
    label ghostMin = nGhosts(cloud), ghostMax = nGhosts(cloud);
    reduce(ownMin, minOp<label>());
    reduce(ownMax, maxOp<label>());
    reduce(ghostMin, minOp<label>());
    reduce(ghostMax, maxOp<label>());
    os  << "    particles decomposed with the box into "
        << decomposition_.blocks() << " blocks: " << ownMin << "-" << ownMax
        << " own and " << ghostMin << "-" << ghostMax
        << " ghost particles per process" << nl;
}


// ************************************************************************* //
