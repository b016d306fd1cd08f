/*---------------------------------------------------------------------------*\
  lbmDemFoam: unit tests of libsuspensionAnalysis
\*---------------------------------------------------------------------------*/

#include "../unitTestMain.H"

int main(int argc, char** argv)
{
    return unitTestMain(argc, argv, true);
}

// ************************************************************************* //
