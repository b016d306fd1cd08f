/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Application
    suspensionScaling

Group
    grpPostProcessingUtilities

Description
    Fits of suspension rheology data (Eigen, weighted least squares, with
    the parameter uncertainties from the covariance of the fit):

    -einstein <table>: the dilute limit eta_r - 1 = [eta] phi + k phi^2
        from rows "phi eta_r sigma" (sigma the standard error of eta_r),
        printing
        \verbatim
        intrinsic viscosity [eta] <value> +- <sigma>
        second-order coefficient k <value> +- <sigma>
        \endverbatim
        and chi^2 per degree of freedom.

    -series <file> [-column n] [-from t0]: mean and standard error of a
        column of a time series (.dat), from time t0 on, by block averages
        (10 blocks), printing "mean <m> stderr <s> samples <n>".

    -study <results.dat> [-output dir] [-group name] [-phiD method]: the
        analysis of the study (libsuspensionAnalysis, doc/study.md "The
        analysis") on the results table of a sweep (columns named by a
        comment line before the rows; rows whose status is not ok
        skipped). Per series (a group's rows of one eta_f, mu_p, D_p):
        Herschel-Bulkley fits per phi; phi_d from the sign change of the
        curvature of ln(1/eta_r) in ln tau, and from the divergence of the
        plateau 1/eta_r below it; beta_eta and beta_tau about the phi_d
        that -phiD picks (automatic, the default: the curvature's, else
        the divergence's; curvature; divergence), the divergence fitted
        from phi -divergenceFrom on (default: all); the collapse onto two
        master curves and C_max against phi. Writes tables (.dat), gnuplot
        scripts and PNGs into dir (default analysis/, one directory per
        series; see studyReport.H) and prints per series, last,
        \verbatim
        phi_d <value> [<low>, <high>]
        beta_eta <value> [<low>, <high>]
        beta_tau <value> [<low>, <high>]
        \endverbatim
        (95 % intervals, that of phi_d propagated into the exponents),
        after the collapse quality and C_max at phi_d.

Usage
    \b suspensionScaling -einstein <table>
    \b suspensionScaling -series <file> -column <n> [-from <t0>]
    \b suspensionScaling -study <results.dat> [-output <dir>] [-group <name>]
        [-phiD automatic|curvature|divergence] [-divergenceFrom <phi>]

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "studyReport.H"
#include "IFstream.H"
#include "IOmanip.H"
#include <Eigen/Dense>
#include <fstream>
#include <sstream>
#include <vector>
#include <cmath>

using namespace Foam;

namespace
{

// Rows of numbers of a text file, '#' comments skipped
std::vector<std::vector<double>> readTable(const fileName& file)
{
    std::ifstream is(file);
    if (!is.good())
    {
        FatalErrorInFunction
            << "Cannot read " << file << exit(FatalError);
    }
    std::vector<std::vector<double>> rows;
    std::string line;
    while (std::getline(is, line))
    {
        const auto hash = line.find('#');
        if (hash != std::string::npos)
        {
            line.erase(hash);
        }
        std::istringstream ls(line);
        std::vector<double> row;
        double v;
        while (ls >> v)
        {
            row.push_back(v);
        }
        if (!row.empty())
        {
            rows.push_back(row);
        }
    }
    return rows;
}


void einstein(const fileName& file)
{
    const auto rows = readTable(file);
    const int n = rows.size();
    if (n < 2)
    {
        FatalErrorInFunction
            << file << ": need at least 2 rows 'phi eta_r sigma'"
            << exit(FatalError);
    }

    // Weighted least squares for eta_r - 1 = a phi + b phi^2
    Eigen::MatrixXd A(n, 2);
    Eigen::VectorXd y(n), w(n);
    for (int i = 0; i < n; ++i)
    {
        if (rows[i].size() < 3 || !(rows[i][2] > 0))
        {
            FatalErrorInFunction
                << file << " row " << i + 1 << ": expected 'phi eta_r sigma'"
                << " with sigma > 0" << exit(FatalError);
        }
        const double phi = rows[i][0];
        A(i, 0) = phi;
        A(i, 1) = phi*phi;
        y(i) = rows[i][1] - 1;
        w(i) = 1/(rows[i][2]*rows[i][2]);
    }

    const Eigen::MatrixXd AtW = A.transpose()*w.asDiagonal();
    const Eigen::Matrix2d N = AtW*A;
    const Eigen::Vector2d p = N.ldlt().solve(AtW*y);
    const Eigen::Matrix2d cov = N.inverse();
    const Eigen::VectorXd r = y - A*p;
    const double chi2 = r.dot(w.asDiagonal()*r);
    const int dof = max(n - 2, 1);

    Info<< "Einstein fit of " << n << " points, eta_r - 1 = [eta] phi + k phi^2"
        << nl
        << "intrinsic viscosity [eta] " << p(0) << " +- " << std::sqrt(cov(0, 0))
        << nl
        << "second-order coefficient k " << p(1) << " +- "
        << std::sqrt(cov(1, 1)) << nl
        << "chi^2/dof " << chi2/dof << " (" << dof << " dof)" << nl;
}


void series(const fileName& file, const label column, const scalar from)
{
    const auto rows = readTable(file);
    std::vector<double> v;
    for (const auto& row : rows)
    {
        if (label(row.size()) > column && row[0] >= from)
        {
            v.push_back(row[column]);
        }
    }
    const int n = v.size();
    const int nBlocks = 10;
    if (n < 2*nBlocks)
    {
        FatalErrorInFunction
            << file << ": only " << n << " samples of column " << column
            << " from t = " << from << "; need " << 2*nBlocks
            << exit(FatalError);
    }

    // Block means: the samples of a time series are correlated
    const int m = n/nBlocks;
    Eigen::VectorXd blocks(nBlocks);
    for (int b = 0; b < nBlocks; ++b)
    {
        double s = 0;
        for (int i = b*m; i < (b + 1)*m; ++i)
        {
            s += v[i];
        }
        blocks(b) = s/m;
    }
    const double mean = blocks.mean();
    const double var = (blocks.array() - mean).square().sum()/(nBlocks - 1);

    Info<< "mean " << setprecision(10) << mean << " stderr "
        << std::sqrt(var/nBlocks) << " samples " << nBlocks*m << nl;
}

//- The -phiD option's method
suspensionAnalysis::studyAnalysis::phiDMethod phiDMethod(const word& w)
{
    using method = suspensionAnalysis::studyAnalysis::phiDMethod;
    for (const method m :
        {method::automatic, method::curvature, method::divergence})
    {
        if (w == suspensionAnalysis::studyAnalysis::name(m))
        {
            return m;
        }
    }
    FatalErrorInFunction
        << "Unknown -phiD method '" << w << "': use automatic (the"
        << " curvature's sign change, else the divergence of 1/eta_r),"
        << " curvature or divergence" << exit(FatalError);
    return method::automatic;
}

} // End anonymous namespace


int main(int argc, char *argv[])
{
    argList::addNote("Fits of suspension rheology data");
    argList::noBanner();
    argList::noParallel();
    argList::removeOption("case");
    argList::addOption("einstein", "table", "Fit eta_r - 1 = [eta] phi + k phi^2");
    argList::addOption("series", "file", "Mean and standard error of a column");
    argList::addOption("column", "n", "Column of -series (0 is time)");
    argList::addOption("from", "t0", "First time of -series");
    argList::addOption("study", "results", "Analysis of a results table");
    argList::addOption("output", "dir", "Directory of -study (analysis)");
    argList::addOption("group", "name", "Only this group of -study");
    argList::addOption
    (
        "phiD", "method",
        "phi_d of -study from: automatic (curvature, else divergence),"
        " curvature or divergence"
    );
    argList::addOption
    (
        "divergenceFrom", "phi",
        "The divergence's fit of -study from this phi on (default: all)"
    );
    argList args(argc, argv, false, false, false);

    if (args.found("einstein"))
    {
        einstein(args.get<fileName>("einstein"));
    }
    else if (args.found("series"))
    {
        series
        (
            args.get<fileName>("series"),
            args.getOrDefault<label>("column", 1),
            args.getOrDefault<scalar>("from", -GREAT)
        );
    }
    else if (args.found("study"))
    {
        suspensionAnalysis::studyAnalysis::options opts;
        opts.phiDFrom =
            phiDMethod(args.getOrDefault<word>("phiD", "automatic"));
        opts.divergenceFrom = args.getOrDefault<scalar>("divergenceFrom", 0);

        // The library reports bad input as std::runtime_error
        try
        {
            const suspensionAnalysis::resultsTable table
            (
                args.get<fileName>("study")
            );
            const studyReport report
            (
                table,
                args.getOrDefault<fileName>("output", "analysis"),
                args.getOrDefault<word>("group", word::null),
                opts
            );
            report.write();
        }
        catch (const std::exception& e)
        {
            FatalErrorInFunction
                << e.what() << exit(FatalError);
        }
    }
    else
    {
        FatalErrorInFunction
            << "Give -einstein <table>, -series <file> or -study <results>"
            << exit(FatalError);
    }
    return 0;
}


// ************************************************************************* //
