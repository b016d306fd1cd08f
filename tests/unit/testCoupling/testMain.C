/*---------------------------------------------------------------------------*\
  lbmDemFoam: unit tests of libLBMDEM (the coupling)
\*---------------------------------------------------------------------------*/

#include "error.H"
#include <gtest/gtest.h>

int main(int argc, char** argv)
{
    ::testing::InitGoogleTest(&argc, argv);

    // Input errors throw, so that refusals can be tested
    Foam::FatalError.throwExceptions();
    Foam::FatalIOError.throwExceptions();

    return RUN_ALL_TESTS();
}

// ************************************************************************* //
