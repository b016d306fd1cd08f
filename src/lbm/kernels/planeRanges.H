/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::lbm::planeRanges

Description
    The lattice planes of one sweep handed to its threads: each thread owns
    a contiguous range of planes and takes them from the front; a thread
    whose range is done takes planes from the back of the range with the
    most left. The threads finish together although the work per plane
    varies (with the particles in it, and with the load of the host's
    cores), and they sweep neighbouring planes, whose streaming writes into
    each other, only where their ranges meet. Each plane is handed out
    once; which thread gets it is not fixed, so what a plane produces must
    not depend on it.

SourceFiles
    planeRanges.H

\*---------------------------------------------------------------------------*/

#ifndef lbm_planeRanges_H
#define lbm_planeRanges_H

#include <atomic>
#include <cstdint>
#include <vector>

namespace Foam
{
namespace lbm
{

/*---------------------------------------------------------------------------*\
                         Class planeRanges Declaration
\*---------------------------------------------------------------------------*/

class planeRanges
{
    //- Per range the next plane from the front and the end, packed so
    //  that one compare-and-swap takes a plane from either side; padded
    //  to a cache line each, so that the threads do not share one
    struct range
    {
        std::atomic<std::uint64_t> loHi;
        char pad[64 - sizeof(std::atomic<std::uint64_t>)];
    };

    std::vector<range> ranges_;

    static std::uint64_t pack(const std::uint32_t lo, const std::uint32_t hi)
    {
        return (std::uint64_t(hi) << 32) | lo;
    }

public:

    //- nT ranges of about nz/nT planes
    planeRanges(const int nz, const int nT)
    :
        ranges_(nT)
    {
        for (int t = 0; t < nT; ++t)
        {
            ranges_[t].loHi.store
            (
                pack(std::uint32_t(std::int64_t(nz)*t/nT),
                     std::uint32_t(std::int64_t(nz)*(t + 1)/nT)),
                std::memory_order_relaxed
            );
        }
    }

    //- The next plane for the thread owning range t, -1 when none is left
    int next(const int t)
    {
        // Its own range, from the front
        std::atomic<std::uint64_t>& own = ranges_[t].loHi;
        std::uint64_t v = own.load(std::memory_order_relaxed);
        while (std::uint32_t(v) < std::uint32_t(v >> 32))
        {
            if (own.compare_exchange_weak(v, v + 1, std::memory_order_relaxed))
            {
                return int(std::uint32_t(v));
            }
        }

        // Then from the back of the range with the most left
        for (;;)
        {
            int victim = -1;
            std::uint32_t most = 0;
            std::uint64_t vv = 0;
            for (std::size_t r = 0; r < ranges_.size(); ++r)
            {
                const std::uint64_t w =
                    ranges_[r].loHi.load(std::memory_order_relaxed);
                const std::uint32_t lo = std::uint32_t(w), hi = std::uint32_t(w >> 32);
                if (hi > lo && hi - lo > most)
                {
                    most = hi - lo;
                    victim = int(r);
                    vv = w;
                }
            }
            if (victim < 0)
            {
                return -1;
            }
            const std::uint32_t hi = std::uint32_t(vv >> 32);
            if
            (
                ranges_[victim].loHi.compare_exchange_weak
                (
                    vv, pack(std::uint32_t(vv), hi - 1),
                    std::memory_order_relaxed
                )
            )
            {
                return int(hi - 1);
            }
        }
    }
};


} // End namespace lbm
} // End namespace Foam

#endif

// ************************************************************************* //
