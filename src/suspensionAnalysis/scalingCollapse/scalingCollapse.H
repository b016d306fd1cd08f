/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::suspensionAnalysis::scalingCollapse

Description
    The collapse of the flow curves onto two master curves,
        eta_r^-1 = |phi_d - phi|^beta_eta f(tau / |phi_d - phi|^beta_tau)
    with f below phi_d and g above it: every point becomes
        X = tau / (|phi_d - phi|^beta_tau D_p),
        Y = eta_r^-1 / |phi_d - phi|^beta_eta,
    with D_p = 1 unless the sizes of a group are combined. Per branch a
    master curve, a weighted polynomial in ln X -> ln Y (errors of
    ln eta_r), is fitted; the quality of the collapse is the rms scatter of
    ln Y about it, per branch and over both (all points pooled). Exact
    collapse leaves only the polynomial's misfit of the master curve;
    wrong exponents or phi_d spread the curves of different phi apart.

    The default degree is 5, not 3: above phi_d, g falls steeply as X
    approaches the scaled yield stress, and on the synthetic study of the
    tests a cubic misfits exactly collapsing data by 0.11 in ln Y there (a
    quintic by 0.03, against 0.12 and more with exponents 0.3 off). The
    degree is lowered to keep two points per coefficient. Near the yield
    stress the scatter in ln Y of noisy data is mostly the noise of X
    times the steep slope of g, so that branch reads larger than the
    noise of eta_r.

    Several series (several sizes, or all groups) are collapsed together
    with each its own phi_d and exponents.

SourceFiles
    scalingCollapse.C

\*---------------------------------------------------------------------------*/

#ifndef suspensionAnalysis_scalingCollapse_H
#define suspensionAnalysis_scalingCollapse_H

#include "flowCurve.H"
#include <Eigen/Dense>
#include <vector>

namespace Foam
{
namespace suspensionAnalysis
{

/*---------------------------------------------------------------------------*\
                       Class scalingCollapse Declaration
\*---------------------------------------------------------------------------*/

class scalingCollapse
{
public:

    //- The branches
    enum branch
    {
        below = 0,
        above = 1
    };

    //- phi_d and the exponents of a series
    struct scaling
    {
        double phiD;
        double betaEta;
        double betaTau;

        //- The D_p that X is divided by (1: none)
        double Dp;
    };

    //- A scaled point
    struct scaledPoint
    {
        double phi;
        double X;
        double Y;

        //- Standard error of ln Y
        double lnErr;

        branch side;

        //- Which series (index into the scalings)
        int set;

        //- ln Y minus the master curve
        double residual;
    };


private:

    // Private Data

        int degree_;
        std::vector<scaledPoint> points_;

        //- Per branch: the master curve in ln X - lnX0_, and its range
        Eigen::VectorXd curve_[2];
        double lnX0_[2];
        double lnXRange_[2][2];
        bool found_[2];
        double quality_[2];
        double qualityAll_;


    // Private Member Functions

        //- Scale the points of one series
        void add
        (
            const std::vector<flowCurve>& curves,
            const scaling& s,
            const int set
        );

        //- Fit the master curves and the scatter
        void fit();


public:

    // Constructors

        //- The collapse of one series
        scalingCollapse
        (
            const std::vector<flowCurve>& curves,
            const scaling& s,
            const int degree = 5
        );

        //- The collapse of several series, each with its scaling
        scalingCollapse
        (
            const std::vector<std::vector<flowCurve>>& series,
            const std::vector<scaling>& s,
            const int degree = 5
        );


    // Member Functions

        //- The scaled points (curves closer to phi_d than 1e-6 left out)
        const std::vector<scaledPoint>& points() const
        {
            return points_;
        }

        //- Whether the branch has a master curve (at least 4 points, for a
        //  straight line)
        bool found(const branch b) const
        {
            return found_[b];
        }

        //- The master curve Y(X) of a branch
        double masterCurve(const branch b, const double X) const;

        //- The range of ln X of a branch
        double lnXMin(const branch b) const
        {
            return lnXRange_[b][0];
        }

        double lnXMax(const branch b) const
        {
            return lnXRange_[b][1];
        }

        //- rms of ln Y about the master curve of a branch
        double quality(const branch b) const
        {
            return quality_[b];
        }

        //- rms of ln Y over the points of both branches
        double quality() const
        {
            return qualityAll_;
        }
};

} // End namespace suspensionAnalysis
} // End namespace Foam

#endif

// ************************************************************************* //
