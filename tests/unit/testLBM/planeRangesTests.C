/*---------------------------------------------------------------------------*\
  lbmDemFoam: the planes of a sweep handed to its threads
\*---------------------------------------------------------------------------*/

#include "planeRanges.H"
#include <gtest/gtest.h>
#include <omp.h>
#include <vector>

using namespace Foam::lbm;

namespace
{

// The planes each thread of a team of nTeam took from nT ranges of nz
// planes, as the kernel takes them: thread t asks for range t only, so
// with fewer threads than ranges the rest must be taken over
std::vector<std::vector<int>> sweep(const int nz, const int nT, const int nTeam)
{
    planeRanges planes(nz, nT);
    std::vector<std::vector<int>> taken(nTeam);
    #pragma omp parallel num_threads(nTeam)
    {
        const int t = omp_get_thread_num();
        for (int z = planes.next(t); z >= 0; z = planes.next(t))
        {
            taken[t].push_back(z);
        }
    }
    return taken;
}

} // End anonymous namespace


// Every plane exactly once, whatever the number of ranges and threads,
// also with fewer threads than ranges and more ranges than planes
TEST(PlaneRanges, eachPlaneOnce)
{
    for (const int nz : {1, 3, 7, 64, 200})
    {
        for (const int nT : {1, 2, 3, 5, 8})
        {
            for (const int nTeam : {1, 2, nT})
            {
                if (nTeam > nT)
                {
                    continue;   // a thread without a range of its own
                }
                for (int repeat = 0; repeat < 10; ++repeat)
                {
                    std::vector<int> count(nz, 0);
                    for (const auto& t : sweep(nz, nT, nTeam))
                    {
                        for (const int z : t)
                        {
                            ASSERT_GE(z, 0);
                            ASSERT_LT(z, nz);
                            ++count[z];
                        }
                    }
                    for (int z = 0; z < nz; ++z)
                    {
                        ASSERT_EQ(count[z], 1)
                            << "plane " << z << " of " << nz << ", " << nT
                            << " ranges, " << nTeam << " threads";
                    }
                }
            }
        }
    }
}


// One thread: its own range front to back, then the others' from their
// backs, the range with the most planes left first
TEST(PlaneRanges, ownRangeFirstThenTheOthersFromTheBack)
{
    planeRanges planes(10, 2);
    std::vector<int> order;
    for (int z = planes.next(0); z >= 0; z = planes.next(0))
    {
        order.push_back(z);
    }
    EXPECT_EQ(order, (std::vector<int>{0, 1, 2, 3, 4, 9, 8, 7, 6, 5}));

    planeRanges three(9, 3);
    EXPECT_EQ(three.next(1), 3);
    EXPECT_EQ(three.next(1), 4);
    EXPECT_EQ(three.next(1), 5);
    EXPECT_EQ(three.next(1), 2);    // ranges 0 and 2 tie: the first
    EXPECT_EQ(three.next(1), 8);    // now range 2 has the most
    EXPECT_EQ(three.next(0), 0);
    EXPECT_EQ(three.next(2), 6);
    EXPECT_EQ(three.next(2), 7);
    EXPECT_EQ(three.next(2), 1);
    EXPECT_EQ(three.next(0), -1);
    EXPECT_EQ(three.next(1), -1);
}


// ************************************************************************* //
