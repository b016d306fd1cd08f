/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "studyReport.H"
#include "OSspecific.H"
#include "IOstreams.H"
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

using namespace Foam::suspensionAnalysis;

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * * //

namespace
{

//- A number as text, p significant digits
std::string num(const double v, const int p = 6)
{
    std::ostringstream os;
    os.precision(p);
    os  << v;
    return os.str();
}


//- "value [low, high]", as the results are printed
std::string withInterval(const estimate& e)
{
    return num(e.value, 4) + " [" + num(e.low, 4) + ", " + num(e.high, 4) + "]";
}


//- A file for writing; throws when it cannot be opened
struct outFile
:
    public std::ofstream
{
    explicit outFile(const Foam::fileName& name)
    :
        std::ofstream(name)
    {
        if (!good())
        {
            throw std::runtime_error("Cannot write " + name);
        }
        precision(8);
    }
};


//- phi of each curve, as a gnuplot word list
std::string phiWords(const std::vector<flowCurve>& curves)
{
    std::string s;
    for (const flowCurve& c : curves)
    {
        s += (s.empty() ? "" : " ") + num(c.phi, 4);
    }
    return s;
}


//- The lines every script starts with
std::string preamble
(
    const std::string& png,
    const std::string& size = "900,600"
)
{
    return
        "set terminal pngcairo size " + size + " noenhanced\n"
        "set output \"" + png + "\"\n"
        "set grid\n"
        "set palette defined (0 \"blue\", 0.5 \"forest-green\", 1 \"red\")\n"
        "unset colorbox\n";
}


//- A line of series.dat; NaN where there is no value
std::string seriesLine(const studyAnalysis& a)
{
    const studySeries& s = a.series();
    const std::string nan3 = " NaN NaN NaN";
    auto triple = [](const estimate& e)
    {
        return " " + num(e.value) + " " + num(e.low) + " " + num(e.high);
    };
    std::string line =
        s.name() + " " + s.group() + " " + num(s.etaF()) + " " + num(s.muP())
      + " " + num(s.Dp());
    line += a.found() ? triple(a.phiD()) : nan3;
    line += a.found() && a.exponents().eta().found
        ? triple(a.exponents().eta().beta) : nan3;
    line += a.found() && a.exponents().tau().found
        ? triple(a.exponents().tau().beta) : nan3;
    line += a.collapsed() ? " " + num(a.collapse().quality()) : " NaN";
    line += a.clusters() && a.clusters()->found()
        ? triple(a.clusters()->atPhiD()) : nan3;
    line += " ";
    line += a.found() ? studyAnalysis::name(a.phiDFrom()) : "none";
    return line;
}

} // End anonymous namespace


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::studyReport::plot
(
    const fileName& dir,
    const std::string& script
) const
{
    if (!gnuplot_)
    {
        return;
    }
    const std::string cmd =
        "cd '" + dir + "' && gnuplot '" + script + "' > /dev/null 2>&1";
    if (std::system(cmd.c_str()) != 0)
    {
        WarningInFunction
            << "gnuplot failed on " << dir/script.c_str() << nl;
    }
}


void Foam::studyReport::writeFlowCurves
(
    const studyAnalysis& a,
    const fileName& dir
) const
{
    const std::vector<flowCurve>& curves = a.series().curves();
    outFile os(dir/"flowCurves.dat");
    os  << "# Flow curves of " << a.series().name()
        << ", one block (index) per phi\n"
        << "# phi gammaDot tau tau_err eta_r eta_r_err inv_eta_r C_max"
        << " packings shearRatio\n";
    for (const flowCurve& c : curves)
    {
        for (std::size_t i = 0; i < c.size(); ++i)
        {
            os  << c.phi << ' ' << c.gammaDot[i] << ' ' << c.tau[i] << ' '
                << c.tauErr[i] << ' ' << c.etaR[i] << ' ' << c.etaRErr[i]
                << ' ' << 1/c.etaR[i] << ' '
                << (c.Cmax.empty() ? std::string("NaN") : num(c.Cmax[i]))
                << ' ' << (c.packings.empty() ? 1 : c.packings[i]) << ' '
                << (c.shearRatio.empty() ? std::string("NaN") : num(c.shearRatio[i]))
                << '\n';
        }
        os  << "\n\n";
    }

    const std::vector<herschelBulkley>& fits = a.herschelBulkleyFits();
    outFile hb(dir/"herschelBulkley.dat");
    hb  << "# Herschel-Bulkley fits tau = tau_y + K gammaDot^n per phi;"
        << " intervals of one standard error\n"
        << "# phi tau_y tau_y_low tau_y_high K K_low K_high n n_low n_high"
        << " chi2 dof fixedN significant  # note\n";
    outFile hc(dir/"herschelBulkleyCurves.dat");
    hc  << "# The fitted tau(gammaDot), one block per phi\n"
        << "# gammaDot tau\n";
    for (std::size_t c = 0; c < curves.size(); ++c)
    {
        const herschelBulkley& f = fits[c];
        hb  << curves[c].phi << ' ' << f.tauY().value << ' ' << f.tauY().low
            << ' ' << f.tauY().high << ' ' << f.K().value << ' ' << f.K().low
            << ' ' << f.K().high << ' ' << f.n().value << ' ' << f.n().low
            << ' ' << f.n().high << ' ' << f.chi2() << ' ' << f.dof() << ' '
            << f.fixedN() << ' ' << f.significantYield()
            << (f.note().empty() ? "" : "  # " + f.note()) << '\n';

        const std::vector<double>& g = curves[c].gammaDot;
        const double g0 = g.front()/3, g1 = g.back();
        for (int i = 0; f.valid() && i <= 40; ++i)
        {
            const double x = g0*std::pow(g1/g0, i/40.0);
            hc  << x << ' ' << f(x) << '\n';
        }
        hc  << "\n\n";
    }
}


void Foam::studyReport::writeCurvature
(
    const studyAnalysis& a,
    const fileName& dir
) const
{
    const jammingTransition& t = a.transition();
    const std::vector<double>& inFit = t.fitPhi();
    outFile os(dir/"curvature.dat");
    os  << "# Quadratic y = a + b x + c x^2, x = ln(tau/Pa), y = ln(1/eta_r),"
        << " per phi; bend = c (x_max - x_min)^2\n"
        << "# phi a b c c_err bend bend_err slope_low x_min x_max n_points"
        << " valid in_fit\n";
    outFile fits(dir/"curvatureFits.dat");
    fits<< "# The quadratics as inv_eta_r(tau), one block per phi\n"
        << "# tau inv_eta_r\n";
    for (const jammingTransition::curvature& k : t.curvatures())
    {
        bool used = false;
        for (const double p : inFit)
        {
            used = used || p == k.phi;
        }
        os  << k.phi << ' ' << k.a << ' ' << k.b << ' ' << k.c << ' '
            << k.cErr << ' ' << k.bend() << ' ' << k.bendErr() << ' '
            << k.slopeLow << ' ' << k.xMin << ' ' << k.xMax << ' '
            << k.nPoints << ' ' << k.valid << ' ' << used << '\n';
        for (int i = 0; k.valid && i <= 30; ++i)
        {
            const double x = k.xMin + (k.xMax - k.xMin)*i/30.0;
            fits<< std::exp(x) << ' ' << std::exp(k.a + k.b*x + k.c*x*x)
                << '\n';
        }
        fits<< "\n\n";
    }
}


void Foam::studyReport::writeTransition
(
    const studyAnalysis& a,
    const fileName& dir
) const
{
    const studySeries& s = a.series();
    const jammingTransition& t = a.transition();
    outFile os(dir/"transition.dat");
    os  << "# series " << s.name() << " group " << s.group() << " eta_f "
        << s.etaF() << " mu_p " << s.muP() << " D_p " << s.Dp() << '\n'
        << "# quantity value low high (95 %) [fit_low fit_high prefactor"
        << " n_points]\n";
    // Both estimates of phi_d, then the one used
    if (t.found())
    {
        os  << "phi_d_curvature " << t.phiD().value << ' ' << t.phiD().low
            << ' ' << t.phiD().high
            << (t.note().empty() ? "" : "  # " + t.note()) << '\n'
            << "phi_before " << t.phiBefore() << '\n'
            << "phi_after " << t.phiAfter() << '\n';
    }
    else
    {
        os  << "phi_d_curvature NaN NaN NaN  # " << t.note() << '\n';
    }
    const viscosityDivergence& dv = a.divergence();
    if (dv.found())
    {
        os  << "phi_d_divergence " << dv.phiD().value << ' ' << dv.phiD().low
            << ' ' << dv.phiD().high << "  # " << dv.note() << '\n';
    }
    else
    {
        os  << "phi_d_divergence NaN NaN NaN  # " << dv.note() << '\n';
    }
    writeDivergence(dv, dir);
    if (!a.found())
    {
        os  << "phi_d NaN NaN NaN  # not found " << a.notFound() << '\n';
        return;
    }
    const estimate& pd = a.phiD();
    os  << "phi_d " << pd.value << ' ' << pd.low << ' ' << pd.high
        << "  # from the " << studyAnalysis::name(a.phiDFrom()) << '\n';

    const criticalExponents& e = a.exponents();
    outFile pts(dir/"exponents.dat");
    pts << "# Points of the power laws: index 0 eta_r^-1 at the lowest rate"
        << " below phi_d, index 1 tau_y above\n"
        << "# phi |phi - phi_d| value ln_err used\n";
    int side = -1;
    for (const criticalExponents::powerLaw* law : {&e.eta(), &e.tau()})
    {
        const std::string name(side < 0 ? "beta_eta" : "beta_tau");
        if (law->found)
        {
            os  << name << ' ' << law->beta.value << ' ' << law->beta.low
                << ' ' << law->beta.high << ' ' << law->betaFit.low << ' '
                << law->betaFit.high << ' ' << law->prefactor << ' '
                << law->nPoints;
        }
        else
        {
            os  << name << " NaN NaN NaN";
        }
        os  << (law->note.empty() ? "" : "  # " + law->note) << '\n';
        for (const auto& p : side < 0 ? e.belowPoints() : e.abovePoints())
        {
            pts << p.phi << ' ' << std::abs(p.phi - pd.value) << ' '
                << p.value << ' ' << p.lnErr << ' ' << p.used << '\n';
        }
        pts << "\n\n";
        side = 1;
    }
    if (a.collapsed())
    {
        const scalingCollapse& c = a.collapse();
        os  << "quality_below " << c.quality(scalingCollapse::below) << '\n'
            << "quality_above " << c.quality(scalingCollapse::above) << '\n'
            << "quality " << c.quality() << '\n';
        writeCollapse(c, dir/"collapse.dat", dir/"collapse-master.dat");
    }
    if (a.clusters())
    {
        const clusterFraction& cf = *a.clusters();
        outFile cl(dir/"clusters.dat");
        cl  << "# C_max against phi: mean over the shear rates and their"
            << " standard deviation\n# phi C_max spread n\n";
        for (const clusterFraction::point& p : cf.points())
        {
            cl  << p.phi << ' ' << p.mean << ' ' << p.spread << ' ' << p.n
                << '\n';
        }
        if (cf.found())
        {
            os  << "C_max_phi_d " << cf.atPhiD().value << ' '
                << cf.atPhiD().low << ' ' << cf.atPhiD().high << '\n';
        }
    }
}


void Foam::studyReport::writeDivergence
(
    const viscosityDivergence& dv,
    const fileName& dir
)
{
    outFile os(dir/"divergence.dat");
    os  << "# phi_d from 1/eta_r = A (phi_d - phi)^beta below it: index 0"
        << " the points (1/eta_r at the lowest rate), index 1 the chi^2"
        << " profile (95 % where chi2 <= " << dv.threshold() << ")\n"
        << "# phi value ln_err used\n";
    for (const criticalExponents::point& p : dv.points())
    {
        os  << p.phi << ' ' << p.value << ' ' << p.lnErr << ' ' << p.used
            << '\n';
    }
    os  << "\n\n# phi_d chi2\n";
    for (const auto& p : dv.profile())
    {
        os  << p.first << ' ' << p.second << '\n';
    }
}


void Foam::studyReport::writeCollapse
(
    const scalingCollapse& c,
    const fileName& pointsFile,
    const fileName& curvesFile
)
{
    int nSets = 0;
    for (const scalingCollapse::scaledPoint& p : c.points())
    {
        nSets = std::max(nSets, p.set + 1);
    }
    outFile os(pointsFile);
    os  << "# Scaled points X = tau/(|phi_d - phi|^beta_tau [D_p]),"
        << " Y = eta_r^-1/|phi_d - phi|^beta_eta;\n"
        << "# index 2 s: series s below phi_d, 2 s + 1: above\n"
        << "# phi X Y ln_err residual\n";
    for (int s = 0; s < nSets; ++s)
    {
        for (const scalingCollapse::branch b :
            {scalingCollapse::below, scalingCollapse::above})
        {
            for (const scalingCollapse::scaledPoint& p : c.points())
            {
                if (p.set == s && p.side == b)
                {
                    os  << p.phi << ' ' << p.X << ' ' << p.Y << ' '
                        << p.lnErr << ' ' << p.residual << '\n';
                }
            }
            os  << "\n\n";
        }
    }

    outFile mc(curvesFile);
    mc  << "# Master curves Y(X): index 0 below phi_d, 1 above\n# X Y\n";
    for (const scalingCollapse::branch b :
        {scalingCollapse::below, scalingCollapse::above})
    {
        for (int i = 0; c.found(b) && i <= 60; ++i)
        {
            const double lnX =
                c.lnXMin(b) + (c.lnXMax(b) - c.lnXMin(b))*i/60.0;
            mc  << std::exp(lnX) << ' ' << c.masterCurve(b, std::exp(lnX))
                << '\n';
        }
        mc  << "\n\n";
    }
}


void Foam::studyReport::writeFlowPlots
(
    const studyAnalysis& a,
    const fileName& dir
) const
{
    const std::vector<flowCurve>& curves = a.series().curves();
    const std::string n = std::to_string(curves.size());
    const std::string last =
        std::to_string(std::max<int>(1, curves.size() - 1));
    const std::string phis = "phis = \"" + phiWords(curves) + "\"\n";
    const std::string key = "set key outside right title \"phi\"\n";
    const std::string name = a.series().name();

    outFile st(dir/"stress.gp");
    st  << preamble("stress.png") << phis << key
        << "set logscale xy\nset xlabel \"shear rate gammaDot (1/s)\"\n"
        << "set ylabel \"shear stress tau (Pa)\"\n"
        << "set title \"" << name << ": stress, Herschel-Bulkley fits\"\n"
        << "plot for [i=0:" << n << "-1] \"flowCurves.dat\" index i u 2:3:4"
        << " w yerrorbars pt 7 ps 0.7 lc palette frac i/" << last << ".0"
        << " t word(phis, i+1), \\\n"
        << "     for [i=0:" << n << "-1] \"herschelBulkleyCurves.dat\" index i"
        << " u 1:2 w l lc palette frac i/" << last << ".0 notitle\n";
    st.close();
    plot(dir, "stress.gp");

    outFile vi(dir/"viscosity.gp");
    vi  << preamble("viscosity.png") << phis << key
        << "set logscale xy\nset xlabel \"shear rate gammaDot (1/s)\"\n"
        << "set ylabel \"relative viscosity eta_r\"\n"
        << "set title \"" << name << ": relative viscosity\"\n"
        << "plot for [i=0:" << n << "-1] \"flowCurves.dat\" index i u 2:5:6"
        << " w yerrorlines pt 7 ps 0.7 lc palette frac i/" << last << ".0"
        << " t word(phis, i+1)\n";
    vi.close();
    plot(dir, "viscosity.gp");

    outFile iv(dir/"inverseViscosity.gp");
    iv  << preamble("inverseViscosity.png") << phis << key
        << "set logscale xy\nset xlabel \"shear stress tau (Pa)\"\n"
        << "set ylabel \"1/eta_r\"\n"
        << "set title \"" << name << ": 1/eta_r against tau, with the"
        << " quadratics in log-log (c > 0 below phi_d, c < 0 above)\"\n"
        << "plot for [i=0:" << n << "-1] \"flowCurves.dat\" index i"
        << " u 3:7:($6/$5**2) w yerrorbars pt 7 ps 0.7 lc palette frac i/"
        << last << ".0 t word(phis, i+1), \\\n"
        << "     for [i=0:" << n << "-1] \"curvatureFits.dat\" index i u 1:2"
        << " w l lc palette frac i/" << last << ".0 notitle\n";
    iv.close();
    plot(dir, "inverseViscosity.gp");
}


void Foam::studyReport::writeDivergencePlot
(
    const studyAnalysis& a,
    const fileName& dir,
    const std::string& band
) const
{
    const viscosityDivergence& dv = a.divergence();
    if (dv.points().empty())
    {
        return;
    }
    outFile os(dir/"divergence.gp");
    os  << preamble("divergence.png", "1100,480")
        << "set multiplot layout 1,2 title \"" << a.series().name()
        << ": phi_d from the divergence of 1/eta_r"
        << (dv.found() ? " at " + withInterval(dv.phiD()) : ": not found")
        << "\"\n" << band << "unset label 1\nset logscale y\n"
        << "set xlabel \"solid fraction phi\"\n"
        << "set ylabel \"1/eta_r at the lowest rate\"\n"
        << "plot \"divergence.dat\" index 0 u 1:($4 > 0 ? $2 : 1/0):"
        << "($2*$3) w yerrorbars pt 7 t \"on the plateau\", \"\" index 0"
        << " u 1:($4 > 0 ? 1/0 : $2) pt 6 t \"not used\"";
    if (dv.found())
    {
        os  << ", [:" << dv.phiD().value << "] " << dv.prefactor() << "*("
            << dv.phiD().value << " - x)**" << dv.beta()
            << " w l lw 2 t \"power law, beta " << num(dv.beta(), 3)
            << "\"";
    }
    os  << "\nunset logscale y\nunset object 1\nunset arrow 1\n"
        << "set xlabel \"phi_d\"\nset ylabel \"chi^2\"\n"
        << "set logscale y\n"
        << "plot \"divergence.dat\" index 1 u 1:2 w l lw 2 t \"chi^2\", "
        << dv.threshold() << " w l dt 2 t \"95 %\"\n"
        << "unset multiplot\n";
    os.close();
    plot(dir, "divergence.gp");
}


void Foam::studyReport::writeTransitionPlots
(
    const studyAnalysis& a,
    const fileName& dir
) const
{
    const jammingTransition& t = a.transition();
    const std::string name = a.series().name();
    std::string band;
    if (a.found())
    {
        const estimate& pd = a.phiD();
        band =
            "set object 1 rect from " + num(pd.low) + ", graph 0 to "
          + num(pd.high) + ", graph 1 fc rgb \"#dddddd\" fs solid behind\n"
            "set arrow 1 from " + num(pd.value) + ", graph 0 to "
          + num(pd.value) + ", graph 1 nohead lw 2 lc rgb \"black\"\n"
            "set label 1 \"phi_d " + withInterval(pd) + " ("
          + studyAnalysis::name(a.phiDFrom()) + ")\" at graph 0.02,"
            " graph 0.95\n";
    }
    writeDivergencePlot(a, dir, band);

    outFile cu(dir/"curvature.gp");
    cu  << preamble("curvature.png", "800,520") << band
        << "set xlabel \"solid fraction phi\"\n"
        << "set ylabel \"" << (t.useBend() ? "bend c (x_max - x_min)^2" : "c")
        << "\"\nset title \"" << name << ": curvature of ln(1/eta_r) in"
        << " ln tau\"\nset xzeroaxis\n"
        << "plot \"curvature.dat\" u 1:" << (t.useBend() ? "6:7" : "4:5")
        << " w yerrorbars pt 7 t \"per phi\"";
    if (t.found() && t.fitPhi().size() > 1)
    {
        cu  << ", \\\n     [" << t.fitPhi().front() << ":" << t.fitPhi().back()
            << "] " << t.fitted(0) << " + (" << t.fitted(1) - t.fitted(0)
            << ")*x w l lw 2 t \"fit about phi_d\"";
    }
    cu  << '\n';
    cu.close();
    plot(dir, "curvature.gp");

    if (a.found())
    {
        const criticalExponents& e = a.exponents();
        outFile ex(dir/"exponents.gp");
        ex  << preamble("exponents.png", "1100,480")
            << "set multiplot layout 1,2 title \"" << name
            << ": critical scaling about phi_d\"\nset logscale xy\n"
            << "set xlabel \"phi_d - phi\"\nset ylabel \"1/eta_r at the"
            << " lowest rate\"\n"
            << "plot \"exponents.dat\" index 0 u 2:($5 > 0 ? $3 : 1/0) pt 7"
            << " t \"used\", \"\" index 0 u 2:($5 > 0 ? 1/0 : $3) pt 6"
            << " t \"off the plateau\"";
        if (e.eta().found)
        {
            ex  << ", " << e.eta().prefactor << "*x**" << e.eta().beta.value
                << " w l t \"beta_eta " << withInterval(e.eta().beta) << "\"";
        }
        ex  << "\nset xlabel \"phi - phi_d\"\nset ylabel \"tau_y (Pa)\"\n";
        bool anyAbove = false;
        for (const criticalExponents::point& p : e.abovePoints())
        {
            anyAbove = anyAbove || p.value > 0;
        }
        if (!anyAbove)
        {
            // (gnuplot refuses a plot without a point: an empty frame)
            ex  << "set label 2 \"no yield stress above phi_d\" at graph"
                << " 0.5, graph 0.5 center\nset xrange [1e-3:1e-1]\n"
                << "set yrange [1:1e6]\nplot 1e-30 notitle";
        }
        else
        {
            ex  << "plot \"exponents.dat\" index 1 u 2:($5 > 0 ? $3 : 1/0)"
                << " pt 7 t \"significant\", \"\" index 1 u 2:($5 > 0 ||"
                << " $3 <= 0 ? 1/0 : $3) pt 6 t \"not significant\"";
        }
        if (e.tau().found)
        {
            ex  << ", " << e.tau().prefactor << "*x**" << e.tau().beta.value
                << " w l t \"beta_tau " << withInterval(e.tau().beta) << "\"";
        }
        ex  << "\nunset multiplot\n";
        ex.close();
        plot(dir, "exponents.gp");
    }

    if (a.collapsed())
    {
        writeCollapsePlot(dir, "collapse", name, false);
    }

    if (a.clusters())
    {
        outFile cl(dir/"clusters.gp");
        cl  << preamble("clusters.png", "800,520") << band
            << "set xlabel \"solid fraction phi\"\n"
            << "set ylabel \"largest contact cluster C_max\"\n"
            << "set title \"" << name << ": C_max, mean and spread over the"
            << " shear rates\"\nset key bottom right\n"
            << "plot \"clusters.dat\" u 1:2:3 w yerrorlines pt 7 t \"C_max\"\n";
        cl.close();
        plot(dir, "clusters.gp");
    }
}


void Foam::studyReport::writeCollapsePlot
(
    const fileName& dir,
    const std::string& stem,
    const std::string& title,
    const bool byDp
) const
{
    outFile os(dir/(stem + ".gp"));
    os  << preamble(stem + ".png", "900,640")
        << "set logscale xy\n"
        << "set xlabel \"X = tau/(|phi_d - phi|^beta_tau"
        << (byDp ? " D_p) (Pa/m)" : ") (Pa)") << "\"\n"
        << "set ylabel \"Y = (1/eta_r)/|phi_d - phi|^beta_eta\"\n"
        << "set colorbox\nset cblabel \"phi\"\n"
        << "set title \"" << title << ": collapse (filled: below phi_d,"
        << " open: above)\"\n"
        << "stats \"" << stem << ".dat\" u 1 nooutput\n"
        << "nBlocks = STATS_blocks\n"
        << "plot for [i=0:nBlocks-1:2] \"" << stem << ".dat\" index i"
        << " u 2:3:1 w p pt 7 ps 0.7 lc palette notitle, \\\n"
        << "     for [i=1:nBlocks-1:2] \"" << stem << ".dat\" index i"
        << " u 2:3:1 w p pt 6 ps 0.7 lc palette notitle, \\\n"
        << "     \"" << stem << "-master.dat\" index 0 u 1:2 w l lw 2"
        << " lc rgb \"black\" t \"f (below)\", \\\n"
        << "     \"" << stem << "-master.dat\" index 1 u 1:2 w l lw 2 dt 2"
        << " lc rgb \"black\" t \"g (above)\"\n";
    os.close();
    plot(dir, stem + ".gp");
}


void Foam::studyReport::writeJointCollapse
(
    const std::vector<const studyAnalysis*>& list,
    const std::string& stem,
    const std::string& title
) const
{
    std::vector<std::vector<flowCurve>> curves;
    std::vector<scalingCollapse::scaling> scalings;
    bool byDp = false;
    for (const studyAnalysis* a : list)
    {
        byDp = byDp || a->series().Dp() != list.front()->series().Dp();
    }
    // Common exponents, the series' weighted by their intervals; each its
    // own phi_d (which the parameters move)
    double wEta = 0, wTau = 0, betaEta = 0, betaTau = 0;
    for (const studyAnalysis* a : list)
    {
        const estimate& e = a->exponents().eta().beta;
        const estimate& t = a->exponents().tau().beta;
        const double we = 1/std::max(1e-12, e.halfWidth()*e.halfWidth());
        const double wt = 1/std::max(1e-12, t.halfWidth()*t.halfWidth());
        betaEta += we*e.value;
        betaTau += wt*t.value;
        wEta += we;
        wTau += wt;
    }
    betaEta /= wEta;
    betaTau /= wTau;
    for (const studyAnalysis* a : list)
    {
        curves.push_back(a->series().curves());
        scalingCollapse::scaling s = a->scaling(byDp ? a->series().Dp() : 1);
        s.betaEta = betaEta;
        s.betaTau = betaTau;
        scalings.push_back(s);
    }
    const scalingCollapse c(curves, scalings);
    writeCollapse(c, dir_/(stem + ".dat"), dir_/(stem + "-master.dat"));
    writeCollapsePlot(dir_, stem, title, byDp);
    Info<< "Collapse of " << title.c_str() << " (" << list.size()
        << " series, each its phi_d, common beta_eta "
        << num(betaEta, 4).c_str() << " and beta_tau "
        << num(betaTau, 4).c_str()
        << (byDp ? ", X divided by D_p" : "") << "): quality below "
        << num(c.quality(scalingCollapse::below), 3).c_str() << ", above "
        << num(c.quality(scalingCollapse::above), 3).c_str() << ", all "
        << num(c.quality(), 3).c_str() << nl;
}


void Foam::studyReport::writePhiDPlot() const
{
    outFile os(dir_/"phiD.gp");
    os  << preamble("phiD.png", "1300,440")
        << "set multiplot layout 1,3 title \"phi_d of the series\"\n"
        << "set ylabel \"phi_d\"\nset offsets graph 0.1, graph 0.1, 0, 0\n"
        << "set xlabel \"friction mu_p\"\n"
        << "plot \"series.dat\" u 4:6:7:8 w yerrorbars pt 7 notitle\n"
        << "set logscale x\nset xlabel \"fluid viscosity eta_f (Pa s)\"\n"
        << "plot \"series.dat\" u 3:6:7:8 w yerrorbars pt 7 notitle\n"
        << "set xlabel \"particle diameter D_p (m)\"\n"
        << "plot \"series.dat\" u 5:6:7:8 w yerrorbars pt 7 notitle\n"
        << "unset multiplot\n";
    os.close();
    plot(dir_, "phiD.gp");
}


void Foam::studyReport::writeStudy() const
{
    outFile os(dir_/"series.dat");
    os  << "# One line per series; intervals 95 %; NaN: not found\n"
        << "# series group eta_f mu_p D_p phi_d phi_d_low phi_d_high"
        << " beta_eta beta_eta_low beta_eta_high beta_tau beta_tau_low"
        << " beta_tau_high quality C_max_phi_d C_max_low C_max_high"
        << " phi_d_from\n";
    for (const auto& a : analyses_)
    {
        os  << seriesLine(*a) << '\n';
    }
    os.close();

    // The collapses of several series: all, and each group of sizes
    std::vector<const studyAnalysis*> all;
    for (const auto& a : analyses_)
    {
        if (a->collapsed())
        {
            all.push_back(a.get());
        }
    }
    if (all.size() > 1)
    {
        writeJointCollapse(all, "collapseAll", "all series");
        for (const studyAnalysis* a : all)
        {
            std::vector<const studyAnalysis*> group;
            bool sizes = false;
            for (const studyAnalysis* b : all)
            {
                if (b->series().group() == a->series().group())
                {
                    group.push_back(b);
                    sizes = sizes || b->series().Dp() != a->series().Dp();
                }
            }
            if (sizes && group.front() == a)
            {
                writeJointCollapse
                (
                    group, a->series().group() + "-collapse",
                    "group " + a->series().group()
                );
            }
        }
    }
    if (analyses_.size() > 1)
    {
        writePhiDPlot();
    }
}


void Foam::studyReport::printShear(const std::vector<flowCurve>& curves)
{
    // A point whose middle hardly shears measures a layer sliding at a
    // plate: its tau/gammaDot is no bulk viscosity
    const double plugBelow = 0.5;
    std::size_t measured = 0, plugs = 0;
    std::ostringstream where;
    for (const flowCurve& c : curves)
    {
        std::size_t n = 0, p = 0;
        for (const double r : c.shearRatio)
        {
            if (std::isfinite(r))
            {
                ++n;
                p += (r < plugBelow);
            }
        }
        measured += n;
        plugs += p;
        if (p)
        {
            where << (plugs == p ? ": phi " : ", ") << c.phi << " (" << p
                << " of " << n << ')';
        }
    }
    if (!measured)
    {
        return;
    }
    Info<< "Shear in the middle half of the gap (shearRatio, bulkShearRate):"
        << " below " << plugBelow << " of the plates' rate at " << plugs
        << " of " << measured << " points" << where.str().c_str() << nl;
    if (plugs)
    {
        Info<< "    (there the middle moves nearly as one block and tau is the"
            << " stress of a layer or band that slides, at a plate or"
            << " within the gap: not the suspension's stress at gammaDot,"
            << " and above phi_d a lower bound of its yield stress)" << nl;
    }
}


void Foam::studyReport::print(const studyAnalysis& a) const
{
    const studySeries& s = a.series();
    Info<< nl << "Series " << s.name().c_str() << " (group "
        << s.group().c_str() << ", eta_f " << s.etaF() << " Pa s, mu_p "
        << s.muP() << ", D_p " << s.Dp() << " m): " << s.curves().size()
        << " phi, " << s.nPoints() << " points";
    const std::size_t averaged = s.nAveraged();
    if (averaged)
    {
        Info<< " (" << averaged << " of them the mean of several packings)";
    }
    if (s.skipped())
    {
        Info<< ", " << s.skipped() << " rows of the group not ok (skipped)";
    }
    Info<< nl;

    printShear(s.curves());

    int fixedN = 0;
    for (const herschelBulkley& f : a.herschelBulkleyFits())
    {
        fixedN += f.fixedN();
    }
    if (fixedN)
    {
        Info<< "Herschel-Bulkley: n fixed at the fallback for " << fixedN
            << " phi (see herschelBulkley.dat)" << nl;
    }
    const jammingTransition& t = a.transition();
    const viscosityDivergence& dv = a.divergence();
    if (!a.found())
    {
        Info<< "phi_d not found " << a.notFound().c_str() << nl;
        return;
    }
    if (a.phiDFrom() == studyAnalysis::phiDMethod::curvature)
    {
        Info<< "Estimator of phi_d: the curvature's sign change"
            << (t.note().empty() ? "" : " (" + t.note() + ")").c_str() << nl
            << "    (the divergence of 1/eta_r: "
            << (dv.found() ? withInterval(dv.phiD()) + " from " : "").c_str()
            << dv.note().c_str() << ")" << nl;
    }
    else
    {
        Info<< "Estimator of phi_d: the divergence of 1/eta_r below it ("
            << dv.note().c_str() << "; beta " << num(dv.beta(), 4).c_str()
            << " at phi_d)" << nl;
        Info<< "    (the curvature: "
            << (t.found() ? withInterval(t.phiD()) + ", not used: " : "").c_str()
            << t.note().c_str() << ")" << nl;
    }
    if (a.collapsed())
    {
        const scalingCollapse& c = a.collapse();
        Info<< "collapse quality (rms of ln Y about the master curves): below "
            << num(c.quality(scalingCollapse::below), 3).c_str() << ", above "
            << num(c.quality(scalingCollapse::above), 3).c_str() << ", all "
            << num(c.quality(), 3).c_str() << nl;
    }
    if (a.clusters() && a.clusters()->found())
    {
        Info<< "C_max at phi_d " << withInterval(a.clusters()->atPhiD()).c_str()
            << nl;
    }

    // The three lines a script greps, last
    Info<< "phi_d " << withInterval(a.phiD()).c_str() << nl;
    for (const criticalExponents::powerLaw* law :
        {&a.exponents().eta(), &a.exponents().tau()})
    {
        const char* name =
            law == &a.exponents().eta() ? "beta_eta" : "beta_tau";
        if (law->found)
        {
            Info<< name << ' ' << withInterval(law->beta).c_str() << nl;
        }
        else
        {
            Info<< name << " not found: " << law->note.c_str() << nl;
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::studyReport::studyReport
(
    const resultsTable& table,
    const fileName& dir,
    const std::string& group,
    const studyAnalysis::options& opts
)
:
    dir_(dir),
    gnuplot_(std::system("command -v gnuplot > /dev/null 2>&1") == 0)
{
    table.require(studySeries::requiredColumns());
    std::vector<std::string> groups = studySeries::groups(table);
    if (!group.empty())
    {
        if (std::find(groups.begin(), groups.end(), group) == groups.end())
        {
            throw std::runtime_error
            (
                table.name() + ": no group '" + group + "' in the table"
            );
        }
        groups = {group};
    }
    for (const std::string& g : groups)
    {
        for (const studySeries& s : studySeries::read(table, g))
        {
            analyses_.emplace_back(new studyAnalysis(s, opts));
        }
    }
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::studyReport::write() const
{
    if (!isDir(dir_) && !mkDir(dir_))
    {
        throw std::runtime_error("Cannot create the directory " + dir_);
    }
    Info<< "Writing the analysis of " << analyses_.size() << " series into "
        << dir_.c_str() << nl;
    if (!gnuplot_)
    {
        Info<< "gnuplot not found: the figures' scripts (.gp) are written,"
            << " no PNGs" << nl;
    }
    for (const auto& a : analyses_)
    {
        const fileName dir = dir_/a->series().name();
        if (!isDir(dir) && !mkDir(dir))
        {
            throw std::runtime_error("Cannot create the directory " + dir);
        }
        writeFlowCurves(*a, dir);
        writeCurvature(*a, dir);
        writeTransition(*a, dir);
        writeFlowPlots(*a, dir);
        writeTransitionPlots(*a, dir);
    }
    writeStudy();
    for (const auto& a : analyses_)
    {
        print(*a);
    }
}


// ************************************************************************* //
