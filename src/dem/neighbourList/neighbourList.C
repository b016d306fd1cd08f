/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "neighbourList.H"
#include "binaryState.H"
#include <algorithm>
#include <cmath>
#include <omp.h>

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

// The distinct cells c-1, c, c+1 along one direction (wrapped if periodic)
int stencil1D(const int c, const int nc, const bool periodic, int out[3])
{
    int n = 0;
    for (int o = -1; o <= 1; ++o)
    {
        int cc = c + o;
        if (periodic)
        {
            cc = (cc + nc) % nc;
        }
        else if (cc < 0 || cc >= nc)
        {
            continue;
        }
        bool seen = false;
        for (int k = 0; k < n; ++k)
        {
            seen = seen || (out[k] == cc);
        }
        if (!seen)
        {
            out[n++] = cc;
        }
    }
    return n;
}


// The neighbour cell of ci at offset o, -1 outside the walls
inline Foam::label cellAt
(
    const int ci[3],
    const int o[3],
    const int nc[3],
    const Foam::boxDomain& domain
)
{
    int cc[3];
    for (int d = 0; d < 3; ++d)
    {
        cc[d] = ci[d] + o[d];
        if (domain.periodic(d))
        {
            cc[d] = (cc[d] + nc[d]) % nc[d];
        }
        else if (cc[d] < 0 || cc[d] >= nc[d])
        {
            return -1;
        }
    }
    return Foam::label(cc[0] + nc[0]*(cc[1] + nc[1]*cc[2]));
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * //

int Foam::dem::nThreadsFor(const label n)
{
    return std::max
    (
        1,
        std::min(omp_get_max_threads(), int(n/minParticlesPerThread))
    );
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::dem::neighbourList::partition() const
{
    const label n = label(offsets_.size()) - 1;
    const label nThreads = nThreadsFor(n);

    threadStart_.setSize(nThreads + 1);
    threadStart_[0] = 0;

    // Balance pairs plus particles (the integration and wall work)
    const scalar total = scalar(nbr_.size()) + max(n, 0);
    label i = 0;
    for (label t = 1; t < nThreads; ++t)
    {
        const scalar target = total*t/nThreads;
        while (i < n && scalar(offsets_[i]) + i < target)
        {
            ++i;
        }
        threadStart_[t] = i;
    }
    threadStart_[nThreads] = max(n, 0);
}


void Foam::dem::neighbourList::bin
(
    const particleCloud& cloud,
    const boxDomain& domain
)
{
    const label n = cloud.size();
    const vector& L = domain.L();

    scalar rMax = 0;
    for (const scalar r : cloud.radius)
    {
        rMax = max(rMax, r);
    }

    // Cells at least as large as the longest listed distance
    const scalar rCell = 2*rMax + skin_;
    scalar invH[3];
    for (direction d = 0; d < 3; ++d)
    {
        nc_[d] = max(1, int(L[d]/rCell));
        invH[d] = nc_[d]/L[d];
    }
    const label nCells = label(nc_[0])*nc_[1]*nc_[2];

    // Half stencil (each pair seen once): the own cell (j > i) and the
    // 13 cells ahead in (z, y, x) order. It needs 3 cells in each
    // periodic direction (else a cell is ahead and behind at once);
    // otherwise all 27 cells with j > i.
    half_ = true;
    for (direction d = 0; d < 3; ++d)
    {
        half_ = half_ && (!domain.periodic(d) || nc_[d] >= 3);
    }

    cellOf_.setSize(n);
    cellStart_.setSize(nCells + 1);
    cellStart_ = 0;
    forAll(cellOf_, i)
    {
        int ic[3];
        for (direction d = 0; d < 3; ++d)
        {
            ic[d] = min(max(int(cloud.x[i][d]*invH[d]), 0), nc_[d] - 1);
        }
        cellOf_[i] = ic[0] + nc_[0]*(ic[1] + nc_[1]*ic[2]);
        ++cellStart_[cellOf_[i] + 1];
    }
    for (label c = 0; c < nCells; ++c)
    {
        cellStart_[c + 1] += cellStart_[c];
    }

    // Stable counting sort: particles listed cell by cell
    cellList_.setSize(n);
    {
        labelList fill(SubList<label>(cellStart_, nCells));
        forAll(cellOf_, i)
        {
            cellList_[fill[cellOf_[i]]++] = i;
        }
    }
}


void Foam::dem::neighbourList::sort(particleCloud& cloud)
{
    const label n = cloud.size();

    cloud.reorder(cellList_);
    for (vectorField& h : wallHistory_)
    {
        vectorField old(h);
        forAll(cellList_, i)
        {
            h[i] = old[cellList_[i]];
        }
    }
    labelList newCellOf(n);
    forAll(cellList_, i)
    {
        newCellOf[i] = cellOf_[cellList_[i]];
    }
    cellOf_.transfer(newCellOf);
    oldIndex_ = cellList_;
    cellList_ = identity(n);
}


void Foam::dem::neighbourList::search
(
    const particleCloud& cloud,
    const boxDomain& domain,
    const label r0,
    const label r1,
    std::vector<label>& buf
)
{
    const boxDomain::periodicImage image = domain.image();
    const vector* __restrict__ x = cloud.x.cdata();
    const scalar* __restrict__ r = cloud.radius.cdata();
    const int* nc = nc_;

    auto addIfClose = [&](const label i, const label j)
    {
        scalar dx = x[i].x() - x[j].x();
        scalar dy = x[i].y() - x[j].y();
        scalar dz = x[i].z() - x[j].z();
        image(dx, dy, dz);
        const scalar rc = r[i] + r[j] + skin_;
        if (dx*dx + dy*dy + dz*dz < rc*rc)
        {
            buf.push_back(j);
        }
    };

    for (label i = r0; i < r1; ++i)
    {
        const std::size_t start = buf.size();
        const label c = cellOf_[i];
        const int ci[3] =
        {
            int(c % nc[0]), int((c/nc[0]) % nc[1]), int(c/(nc[0]*nc[1]))
        };

        if (half_)
        {
            for (label p = cellStart_[c]; p < cellStart_[c + 1]; ++p)
            {
                const label j = cellList_[p];
                if (j > i)
                {
                    addIfClose(i, j);
                }
            }
            for (int oz = 0; oz <= 1; ++oz)
            for (int oy = (oz ? -1 : 0); oy <= 1; ++oy)
            for (int ox = (oz || oy ? -1 : 1); ox <= 1; ++ox)
            {
                const int o[3] = {ox, oy, oz};
                const label cc = cellAt(ci, o, nc, domain);
                if (cc < 0)
                {
                    continue;
                }
                for (label p = cellStart_[cc]; p < cellStart_[cc + 1]; ++p)
                {
                    addIfClose(i, cellList_[p]);
                }
            }
        }
        else
        {
            int sx[3], sy[3], sz[3];
            const int nx = stencil1D(ci[0], nc[0], domain.periodic(0), sx);
            const int ny = stencil1D(ci[1], nc[1], domain.periodic(1), sy);
            const int nz = stencil1D(ci[2], nc[2], domain.periodic(2), sz);
            for (int a = 0; a < nz; ++a)
            for (int b = 0; b < ny; ++b)
            for (int e = 0; e < nx; ++e)
            {
                const label cc = sx[e] + nc[0]*(sy[b] + nc[1]*sz[a]);
                for (label p = cellStart_[cc]; p < cellStart_[cc + 1]; ++p)
                {
                    const label j = cellList_[p];
                    if (j > i)
                    {
                        addIfClose(i, j);
                    }
                }
            }
        }
        rowLength_[i] = label(buf.size() - start);
    }
}


void Foam::dem::neighbourList::carryHistory(const label r0, const label r1)
{
    if (oldNbr_.empty())
    {
        return;
    }

    auto find = [&](const label a, const label b, vector& h)
    {
        for (label q = oldOffsets_[a]; q < oldOffsets_[a + 1]; ++q)
        {
            if (oldNbr_[q] == b)
            {
                h = oldHistory_[q];
                return true;
            }
        }
        return false;
    };

    for (label i = r0; i < r1; ++i)
    {
        const label a = oldIndex_[i];
        for (label k = offsets_[i]; k < offsets_[i + 1]; ++k)
        {
            const label b = oldIndex_[nbr_[k]];
            vector h;
            if (find(a, b, h))
            {
                history_[k] = h;
            }
            else if (find(b, a, h))
            {
                history_[k] = -h;
            }
        }
    }
}


void Foam::dem::neighbourList::carryHistory
(
    const particleCloud& cloud,
    const pairHistories& byId,
    const label r0,
    const label r1
)
{
    if (byId.empty())
    {
        return;
    }
    const label* id = cloud.id.cdata();
    for (label i = r0; i < r1; ++i)
    {
        for (label k = offsets_[i]; k < offsets_[i + 1]; ++k)
        {
            const label j = nbr_[k];
            const auto iter = byId.find(pairKey(id[i], id[j]));
            if (iter != byId.end())
            {
                history_[k] = id[i] < id[j] ? iter->second : -iter->second;
            }
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::dem::neighbourList::neighbourList
(
    const scalar skin,
    const label sortInterval
)
:
    skin_(skin),
    sortInterval_(sortInterval),
    offsets_(1, 0),
    nbr_(),
    history_(),
    wallHistory_(),
    x0_(),
    nBuilds_(0),
    threadStart_(),
    half_(true)
{
    nc_[0] = nc_[1] = nc_[2] = 1;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::dem::neighbourList::setSizes
(
    const label nParticles,
    const label nWalls
)
{
    wallHistory_.setSize(nWalls);
    for (vectorField& h : wallHistory_)
    {
        h.setSize(nParticles, Zero);
    }
}


const Foam::labelList& Foam::dem::neighbourList::threadStart() const
{
    if (threadStart_.size() != nThreadsFor(label(offsets_.size()) - 1) + 1)
    {
        partition();
    }
    return threadStart_;
}


void Foam::dem::neighbourList::build
(
    particleCloud& cloud,
    const boxDomain& domain
)
{
    buildRows(cloud, domain, nullptr);
}


void Foam::dem::neighbourList::buildRows
(
    particleCloud& cloud,
    const boxDomain& domain,
    const pairHistories* byId
)
{
    const label n = cloud.size();

    // Cells, the counting sort and the particle sort: one thread
    #pragma omp single
    {
        bin(cloud, domain);

        // oldIndex_[i]: index before this build of the particle now at i
        oldIndex_ = identity(n);

        // Histories by ids: no old list, no sort (the caller sorted)
        if (!byId)
        {
            // Keep the old list (old indices) for the history transfer
            oldOffsets_ = std::move(offsets_);
            oldNbr_ = std::move(nbr_);
            oldHistory_ = std::move(history_);

            if (sortDue())
            {
                sort(cloud);
            }
        }

        rowBuffer_.resize(omp_get_num_threads());
        rowLength_.assign(n, 0);
        offsets_.assign(n + 1, 0);
    }

    const int t = omp_get_thread_num();
    const int nT = omp_get_num_threads();
    const label r0 = label((long(n)*t)/nT);
    const label r1 = label((long(n)*(t + 1))/nT);

    // Rows r0 .. r1 - 1 into this thread's buffer
    std::vector<label>& buf = rowBuffer_[t];
    buf.clear();
    search(cloud, domain, r0, r1, buf);

    #pragma omp barrier
    #pragma omp single
    {
        for (label i = 0; i < n; ++i)
        {
            offsets_[i + 1] = offsets_[i] + rowLength_[i];
        }
        nbr_.resize(offsets_[n]);
        history_.assign(offsets_[n], Zero);
    }

    // Copy the rows, then move the history of the pairs that were in
    // contact
    std::copy(buf.begin(), buf.end(), nbr_.begin() + offsets_[r0]);
    if (byId)
    {
        carryHistory(cloud, *byId, r0, r1);
    }
    else
    {
        carryHistory(r0, r1);
    }

    #pragma omp barrier
    #pragma omp single
    {
        x0_ = cloud.x;
        ++nBuilds_;
        partition();
        oldOffsets_.clear();
        oldNbr_.clear();
        oldHistory_.clear();
    }
}


void Foam::dem::neighbourList::build
(
    particleCloud& cloud,
    const boxDomain& domain,
    const pairHistories& byId
)
{
    buildRows(cloud, domain, &byId);
}


void Foam::dem::neighbourList::sortByCell
(
    particleCloud& cloud,
    const boxDomain& domain
)
{
    bin(cloud, domain);
    sort(cloud);
}


void Foam::dem::neighbourList::historiesById
(
    const particleCloud& cloud,
    const label nOwned,
    pairHistories& byId
) const
{
    const label n = label(offsets_.size()) - 1;
    const label* id = cloud.id.cdata();
    for (label i = 0; i < n; ++i)
    {
        for (label k = offsets_[i]; k < offsets_[i + 1]; ++k)
        {
            const label j = nbr_[k];
            const vector& h = history_[k];
            if ((i < nOwned || j < nOwned) && h != vector::zero)
            {
                byId[pairKey(id[i], id[j])] = id[i] < id[j] ? h : -h;
            }
        }
    }
}


Foam::scalar Foam::dem::neighbourList::maxDisplacementSqr
(
    const particleCloud& cloud,
    const boxDomain& domain
) const
{
    const boxDomain::periodicImage image = domain.image();
    const label n = cloud.size();
    const vector* __restrict__ x = cloud.x.cdata();
    const vector* __restrict__ x0 = x0_.cdata();

    // Serial: the step fuses this check into its own parallel loop; the
    // packing generator calls it every iteration on little work
    scalar d2max = 0;
    for (label i = 0; i < n; ++i)
    {
        scalar dx = x[i].x() - x0[i].x();
        scalar dy = x[i].y() - x0[i].y();
        scalar dz = x[i].z() - x0[i].z();
        image(dx, dy, dz);
        d2max = std::max(d2max, dx*dx + dy*dy + dz*dz);
    }
    return d2max;
}


void Foam::dem::neighbourList::write(Ostream& os) const
{
    os.writeEntry("nBuilds", nBuilds_);
    os.writeEntry("nPairs", label(nbr_.size()));
    os.writeEntry("nWalls", wallHistory_.size());
    binaryState::writeBlock(os, "offsets", offsets_.data(), offsets_.size());
    binaryState::writeBlock(os, "neighbours", nbr_.data(), nbr_.size());
    binaryState::writeBlock(os, "history", history_.data(), history_.size());
    binaryState::writeBlock(os, "x0", x0_.cdata(), x0_.size());
    forAll(wallHistory_, wi)
    {
        binaryState::writeBlock
        (
            os, "wallHistory", wallHistory_[wi].cdata(),
            wallHistory_[wi].size()
        );
    }
}


void Foam::dem::neighbourList::read(Istream& is, const label nParticles)
{
    nBuilds_ = binaryState::readEntry<label>(is, "nBuilds");
    const label nPairs = binaryState::readEntry<label>(is, "nPairs");
    const label nWalls = binaryState::readEntry<label>(is, "nWalls");

    if (nWalls != wallHistory_.size())
    {
        FatalIOErrorInFunction(is)
            << "The saved contacts are for " << nWalls << " walls; the case"
            << " has " << wallHistory_.size() << exit(FatalIOError);
    }

    offsets_.resize(nParticles + 1);
    nbr_.resize(nPairs);
    history_.resize(nPairs);
    x0_.setSize(nParticles);

    binaryState::readBlock(is, "offsets", offsets_.data(), offsets_.size());
    binaryState::readBlock(is, "neighbours", nbr_.data(), nbr_.size());
    binaryState::readBlock(is, "history", history_.data(), history_.size());
    binaryState::readBlock(is, "x0", x0_.data(), x0_.size());
    for (vectorField& h : wallHistory_)
    {
        h.setSize(nParticles);
        binaryState::readBlock(is, "wallHistory", h.data(), h.size());
    }
    if (offsets_[nParticles] != nPairs)
    {
        FatalIOErrorInFunction(is)
            << "Inconsistent neighbour list in the saved contacts"
            << exit(FatalIOError);
    }
    threadStart_.clear();
}


// ************************************************************************* //
