/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later

Description
    Instantiates and registers the solvers: each lattice in single and double
    precision, under "<lattice>-<precision>".

\*---------------------------------------------------------------------------*/

#include "LbmSolver.H"
#include "addToRunTimeSelectionTable.H"

#define makeLbmSolver(Lattice, Real, Precision)                               \
    typedef LbmSolver<Lattice, Real> LbmSolver##Lattice##Precision;          \
    defineTemplateTypeNameAndDebugWithName                                    \
    (                                                                         \
        LbmSolver##Lattice##Precision,                                        \
        "LbmSolver<" #Lattice "," #Precision ">",                             \
        0                                                                     \
    );                                                                        \
    lbmSolver::adddomainConstructorToTable<LbmSolver##Lattice##Precision>    \
        addLbmSolver##Lattice##Precision##ToTable_(#Lattice "-" #Precision);

namespace Foam
{
namespace lbm
{
    makeLbmSolver(D3Q15, double, double)
    makeLbmSolver(D3Q15, float, single)
    makeLbmSolver(D3Q19, double, double)
    makeLbmSolver(D3Q19, float, single)
}
}

// ************************************************************************* //
