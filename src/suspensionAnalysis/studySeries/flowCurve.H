/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::suspensionAnalysis::flowCurve

Description
    The measured flow curve of one solid fraction: the points (shear rate,
    stress, relative viscosity and their standard errors, largest contact
    cluster, packings averaged), ordered by shear rate. SI units: gammaDot
    in 1/s, tau in Pa.

\*---------------------------------------------------------------------------*/

#ifndef suspensionAnalysis_flowCurve_H
#define suspensionAnalysis_flowCurve_H

#include <vector>

namespace Foam
{
namespace suspensionAnalysis
{

/*---------------------------------------------------------------------------*\
                          Struct flowCurve Declaration
\*---------------------------------------------------------------------------*/

struct flowCurve
{
    double phi = 0;
    std::vector<double> gammaDot;
    std::vector<double> tau;
    std::vector<double> tauErr;
    std::vector<double> etaR;
    std::vector<double> etaRErr;

    //- C_max per point; empty when the table has no C_max column
    std::vector<double> Cmax;

    //- Shear rate in the middle of the gap over the plates' rate per
    //  point (the table's shearRatio); empty when the table has no such
    //  column, NaN for a row without it (a point run before it existed)
    std::vector<double> shearRatio;

    //- The packings (seeds) averaged into each point; empty: one each
    std::vector<double> packings;

    //- Number of points
    std::size_t size() const
    {
        return gammaDot.size();
    }
};

} // End namespace suspensionAnalysis
} // End namespace Foam

#endif

// ************************************************************************* //
