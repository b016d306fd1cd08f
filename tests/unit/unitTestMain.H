/*---------------------------------------------------------------------------*\
  lbmDemFoam: the main of the GoogleTest unit tests
\*---------------------------------------------------------------------------*/

#ifndef unitTestMain_H
#define unitTestMain_H

#include "error.H"
#include <gtest/gtest.h>
#include <fenv.h>

//- Run the tests; input errors throw, so that refusals can be tested;
//  trapFpe traps floating-point errors as the solver does (FOAM_SIGFPE),
//  so that a division by zero in a kernel fails the test
inline int unitTestMain(int argc, char** argv, const bool trapFpe)
{
    ::testing::InitGoogleTest(&argc, argv);

    if (trapFpe)
    {
        feenableexcept(FE_DIVBYZERO | FE_INVALID | FE_OVERFLOW);
    }

    Foam::FatalError.throwExceptions();
    Foam::FatalIOError.throwExceptions();

    return RUN_ALL_TESTS();
}

#endif

// ************************************************************************* //
