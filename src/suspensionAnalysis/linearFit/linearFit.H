/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::suspensionAnalysis::linearFit

Description
    Weighted linear least squares y ~ A p with the standard errors sigma of
    y (weights 1/sigma^2), the building block of every estimator of the
    analysis.

    The covariance (A^T W A)^-1 holds when the stated errors are right.
    When chi^2/dof > 1 the errors understate the scatter (or the model
    misses some of the data's shape), so scaledCovariance() multiplies it
    by chi^2/dof, and the 95 % quantile is then Student's t for dof degrees
    of freedom (the scale is itself estimated from few points); otherwise
    the normal 1.96.

SourceFiles
    linearFit.C

\*---------------------------------------------------------------------------*/

#ifndef suspensionAnalysis_linearFit_H
#define suspensionAnalysis_linearFit_H

#include <Eigen/Dense>
#include <vector>

namespace Foam
{
namespace suspensionAnalysis
{

/*---------------------------------------------------------------------------*\
                          Class linearFit Declaration
\*---------------------------------------------------------------------------*/

class linearFit
{
    // Private Data

        Eigen::VectorXd p_;
        Eigen::MatrixXd cov_;
        Eigen::VectorXd residuals_;
        double chi2_;
        int dof_;


public:

    // Constructors

        //- Fit y ~ A p; sigma > 0 for every row, at least as many rows as
        //  columns (throws std::invalid_argument otherwise)
        linearFit
        (
            const Eigen::MatrixXd& A,
            const Eigen::VectorXd& y,
            const Eigen::VectorXd& sigma
        );


    // Static Functions

        //- Design matrix of a polynomial of the given degree in x - x0:
        //  columns 1, (x - x0), (x - x0)^2, ...
        static Eigen::MatrixXd polynomial
        (
            const std::vector<double>& x,
            const int degree,
            const double x0 = 0
        );

        //- The two-sided 95 % quantile of Student's t with dof degrees of
        //  freedom (1.96 for dof >= 200)
        static double studentT95(const int dof);


    // Member Functions

        //- The fitted parameters
        const Eigen::VectorXd& coefficients() const
        {
            return p_;
        }

        //- One fitted parameter
        double operator[](const int i) const
        {
            return p_(i);
        }

        //- Covariance from the stated errors
        const Eigen::MatrixXd& covariance() const
        {
            return cov_;
        }

        //- max(1, chi^2/dof): the factor applied by scaledCovariance
        double scale() const;

        //- Covariance, scaled by chi^2/dof when that is > 1
        Eigen::MatrixXd scaledCovariance() const
        {
            return scale()*cov_;
        }

        //- Standard error of parameter i (from the scaled covariance)
        double sigma(const int i) const;

        //- The 95 % quantile that goes with scaledCovariance
        double quantile95() const;

        //- Half-width of the 95 % interval of parameter i
        double halfWidth95(const int i) const
        {
            return quantile95()*sigma(i);
        }

        //- y - A p
        const Eigen::VectorXd& residuals() const
        {
            return residuals_;
        }

        double chi2() const
        {
            return chi2_;
        }

        //- Rows - parameters
        int dof() const
        {
            return dof_;
        }
};

} // End namespace suspensionAnalysis
} // End namespace Foam

#endif

// ************************************************************************* //
