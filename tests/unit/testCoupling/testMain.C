/*---------------------------------------------------------------------------*\
  lbmDemFoam: unit tests of libLBMDEM (the coupling)
\*---------------------------------------------------------------------------*/

#include "../unitTestMain.H"

int main(int argc, char** argv)
{
    return unitTestMain(argc, argv, false);
}

// ************************************************************************* //
