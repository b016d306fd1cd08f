/*---------------------------------------------------------------------------*\
  lbmDemFoam: unit tests of libDEM
\*---------------------------------------------------------------------------*/

#include "error.H"
#include <gtest/gtest.h>
#include <fenv.h>

int main(int argc, char** argv)
{
    ::testing::InitGoogleTest(&argc, argv);

    // Trap floating-point errors as the solver does (FOAM_SIGFPE), so
    // that a division by zero in a kernel fails the test
    feenableexcept(FE_DIVBYZERO | FE_INVALID | FE_OVERFLOW);

    // Input errors throw, so that refusals can be tested
    Foam::FatalError.throwExceptions();
    Foam::FatalIOError.throwExceptions();

    return RUN_ALL_TESTS();
}

// ************************************************************************* //
