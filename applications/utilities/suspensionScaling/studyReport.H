/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::studyReport

Description
    The -study mode of suspensionScaling: runs the analysis of the study
    (libsuspensionAnalysis) on every series of the chosen groups of a
    results table, writes its tables and figures, and prints the results.

    Per series, into <dir>/<series>/:
    \verbatim
    flowCurves.dat          phi gammaDot tau tau_err eta_r eta_r_err
                            inv_eta_r C_max packings shearRatio, one block
                            per phi
    herschelBulkley.dat     the fit per phi (intervals: one standard error)
    herschelBulkleyCurves.dat   the fitted tau(gammaDot), one block per phi
    curvature.dat           a b c c_err bend bend_err slope_low per phi
    curvatureFits.dat       the quadratics, inv_eta_r(tau), one block per phi
    transition.dat          phi_d of both estimators and the one used,
                            beta_eta, beta_tau (95 % intervals),
                            prefactors, collapse quality, C_max at phi_d
    divergence.dat          1/eta_r at the lowest rate per phi (used or
                            not), and chi^2 against phi_d
    exponents.dat           the points of the two power laws
    collapse.dat            X Y per point, below (index 0), above (index 1)
    collapse-master.dat     the master curves, below and above
    clusters.dat            C_max mean and spread per phi
    stress.png              tau - gammaDot, log-log, one curve per phi
    viscosity.png           eta_r - gammaDot
    inverseViscosity.png    eta_r^-1 - tau, log-log, with the quadratics
    curvature.png           the bend against phi and phi_d
    divergence.png          1/eta_r - phi with A (phi_d - phi)^beta, and
                            chi^2 - phi_d
    exponents.png           the power laws about phi_d
    collapse.png            both branches and their master curves
    clusters.png            C_max - phi, with phi_d
    \endverbatim
    and into <dir>: series.dat (one line per series: parameters, phi_d,
    exponents, quality, C_max at phi_d, and the estimator of phi_d),
    collapseAll.dat/png (every series about its own phi_d, with common
    exponents, the series' weighted by
    the widths of their intervals: per-series exponents scatter by their
    noise and would spread the curves apart; X divided by D_p when the
    series differ in D_p), <group>-collapse.dat/png for a group of several
    sizes, and phiD.png (phi_d against mu_p, eta_f and D_p) when there is
    more than one series. Each figure has its gnuplot script (.gp) beside
    it; without gnuplot only the scripts are written.

SourceFiles
    studyReport.C

\*---------------------------------------------------------------------------*/

#ifndef studyReport_H
#define studyReport_H

#include "studyAnalysis.H"
#include "resultsTable.H"
#include "fileName.H"
#include <memory>
#include <string>
#include <vector>

namespace Foam
{

/*---------------------------------------------------------------------------*\
                         Class studyReport Declaration
\*---------------------------------------------------------------------------*/

class studyReport
{
    // Private Data

        //- Output directory
        fileName dir_;

        //- Whether gnuplot is there to turn the scripts into PNGs
        bool gnuplot_;

        //- The analyses, one per series, in table order
        std::vector<std::unique_ptr<suspensionAnalysis::studyAnalysis>>
            analyses_;


    // Private Member Functions

        //- Run one script in a directory (when gnuplot is there)
        void plot(const fileName& dir, const std::string& script) const;

        //- Per series: the measured and fitted flow curves
        void writeFlowCurves
        (
            const suspensionAnalysis::studyAnalysis& a,
            const fileName& dir
        ) const;

        //- Per series: curvatures and the quadratics
        void writeCurvature
        (
            const suspensionAnalysis::studyAnalysis& a,
            const fileName& dir
        ) const;

        //- Per series: phi_d, exponents, their points, C_max
        void writeTransition
        (
            const suspensionAnalysis::studyAnalysis& a,
            const fileName& dir
        ) const;

        //- Per series: the points and chi^2 profile of the divergence
        static void writeDivergence
        (
            const suspensionAnalysis::viscosityDivergence& dv,
            const fileName& dir
        );

        //- Scaled points and master curves of a collapse
        static void writeCollapse
        (
            const suspensionAnalysis::scalingCollapse& c,
            const fileName& pointsFile,
            const fileName& curvesFile
        );

        //- Per series: the figures' scripts
        void writeFlowPlots
        (
            const suspensionAnalysis::studyAnalysis& a,
            const fileName& dir
        ) const;

        void writeTransitionPlots
        (
            const suspensionAnalysis::studyAnalysis& a,
            const fileName& dir
        ) const;

        //- Per series: the divergence's points, fit and chi^2 profile,
        //  with the band of the phi_d used
        void writeDivergencePlot
        (
            const suspensionAnalysis::studyAnalysis& a,
            const fileName& dir,
            const std::string& band
        ) const;

        //- A collapse figure (stem.dat, stem-master.dat -> stem.png)
        void writeCollapsePlot
        (
            const fileName& dir,
            const std::string& stem,
            const std::string& title,
            const bool byDp
        ) const;

        //- The study-wide tables and figures
        void writeStudy() const;

        //- The collapse of several series (all, or a group's sizes)
        void writeJointCollapse
        (
            const std::vector<const suspensionAnalysis::studyAnalysis*>& list,
            const std::string& stem,
            const std::string& title
        ) const;

        //- phi_d against mu_p, eta_f and D_p
        void writePhiDPlot() const;

        //- The results of one series on Info
        void print(const suspensionAnalysis::studyAnalysis& a) const;

        //- On Info: the points whose middle moves nearly as a plug
        //  (shearRatio below 0.5), if the table has the column
        static void printShear
        (
            const std::vector<suspensionAnalysis::flowCurve>& curves
        );


public:

    // Constructors

        //- Analyse the series of one group of the table, or of all groups
        //  (group empty); throws std::runtime_error on a bad table
        studyReport
        (
            const suspensionAnalysis::resultsTable& table,
            const fileName& dir,
            const std::string& group,
            const suspensionAnalysis::studyAnalysis::options& opts
        );


    // Member Functions

        //- Write the tables and figures, print the results
        void write() const;
};

} // End namespace Foam

#endif

// ************************************************************************* //
