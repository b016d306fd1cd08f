/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "linearFit.H"
#include <algorithm>
#include <cmath>
#include <stdexcept>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::suspensionAnalysis::linearFit::linearFit
(
    const Eigen::MatrixXd& A,
    const Eigen::VectorXd& y,
    const Eigen::VectorXd& sigma
)
:
    chi2_(0),
    dof_(int(A.rows()) - int(A.cols()))
{
    if (A.rows() != y.size() || A.rows() != sigma.size())
    {
        throw std::invalid_argument("linearFit: rows of A, y and sigma differ");
    }
    if (dof_ < 0)
    {
        throw std::invalid_argument("linearFit: fewer points than parameters");
    }
    if (!((sigma.array() > 0).all()))
    {
        throw std::invalid_argument("linearFit: an error sigma is not > 0");
    }

    // Rows scaled by 1/sigma; QR of that for the parameters (better
    // conditioned than the normal equations), R^-1 R^-T for the covariance
    const Eigen::VectorXd w = sigma.cwiseInverse();
    const Eigen::MatrixXd Aw = w.asDiagonal()*A;
    const Eigen::VectorXd yw = w.cwiseProduct(y);

    const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(Aw);
    if (qr.rank() < A.cols())
    {
        throw std::invalid_argument("linearFit: rank-deficient design");
    }
    p_ = qr.solve(yw);
    cov_ = (Aw.transpose()*Aw).inverse();
    residuals_ = y - A*p_;
    chi2_ = (w.cwiseProduct(residuals_)).squaredNorm();
}


// * * * * * * * * * * * * * * * Static Functions  * * * * * * * * * * * * * //

Eigen::MatrixXd Foam::suspensionAnalysis::linearFit::polynomial
(
    const std::vector<double>& x,
    const int degree,
    const double x0
)
{
    Eigen::MatrixXd A(x.size(), degree + 1);
    for (std::size_t i = 0; i < x.size(); ++i)
    {
        double t = 1;
        for (int k = 0; k <= degree; ++k)
        {
            A(i, k) = t;
            t *= x[i] - x0;
        }
    }
    return A;
}


double Foam::suspensionAnalysis::linearFit::studentT95(const int dof)
{
    // Two-sided 95 % quantiles (t_0.975) for 1..30 degrees of freedom
    static const double t[30] =
    {
        12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262,
        2.228, 2.201, 2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101,
        2.093, 2.086, 2.080, 2.074, 2.069, 2.064, 2.060, 2.056, 2.052,
        2.048, 2.045, 2.042
    };
    if (dof < 1)
    {
        return t[0];
    }
    if (dof <= 30)
    {
        return t[dof - 1];
    }
    // Beyond the table: 1.96 (1 + 1.2/dof) is within 0.3 % of t_0.975
    return dof >= 200 ? 1.96 : 1.96*(1 + 1.2/dof);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

double Foam::suspensionAnalysis::linearFit::scale() const
{
    return dof_ > 0 ? std::max(1.0, chi2_/dof_) : 1.0;
}


double Foam::suspensionAnalysis::linearFit::sigma(const int i) const
{
    return std::sqrt(scale()*cov_(i, i));
}


double Foam::suspensionAnalysis::linearFit::quantile95() const
{
    return scale() > 1 ? studentT95(dof_) : 1.96;
}


// ************************************************************************* //
