/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "studyAnalysis.H"
#include <stdexcept>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::suspensionAnalysis::studyAnalysis::studyAnalysis
(
    const studySeries& series,
    const options& opts
)
:
    series_(series),
    transition_(series.curves(), opts.nSide, opts.useBend),
    phiDAsked_(opts.phiDFrom),
    phiDFrom_(opts.phiDFrom)
{
    const std::vector<flowCurve>& curves = series_.curves();
    for (const flowCurve& c : curves)
    {
        fits_.push_back
        (
            herschelBulkley(c.gammaDot, c.tau, c.tauErr, opts.hb)
        );
    }
    viscosityDivergence::options dv;
    dv.maxPlateauSlope = opts.maxPlateauSlope;
    dv.yieldSignificance = opts.yieldSignificance;
    dv.phiMin = opts.divergenceFrom;
    divergence_.reset
    (
        new viscosityDivergence(curves, transition_.curvatures(), fits_, dv)
    );

    // The curvature's sign change where it stands on curves whose
    // curvature is significant; else the divergence; else the curvature's
    // change among all curves (which noise alone can make)
    if (phiDFrom_ == phiDMethod::automatic)
    {
        phiDFrom_ =
            (transition_.significant() || !divergence_->found())
          ? phiDMethod::curvature : phiDMethod::divergence;
    }
    if (phiDFrom_ == phiDMethod::curvature && transition_.found())
    {
        phiD_ = transition_.phiD();
    }
    else if (phiDFrom_ == phiDMethod::divergence && divergence_->found())
    {
        phiD_ = divergence_->phiD();
    }
    else
    {
        return;
    }

    const estimate& phiD = phiD_;
    exponents_.reset
    (
        new criticalExponents
        (
            criticalExponents::lowStressPoints
            (
                curves, transition_.curvatures(), phiD.value,
                opts.maxPlateauSlope
            ),
            criticalExponents::yieldStressPoints
            (
                curves, fits_, phiD.value, opts.yieldSignificance
            ),
            phiD
        )
    );
    if (exponents_->eta().found && exponents_->tau().found)
    {
        collapse_.reset
        (
            new scalingCollapse(curves, scaling(), opts.masterDegree)
        );
    }

    bool hasCmax = false;
    for (const flowCurve& c : curves)
    {
        hasCmax = hasCmax || !c.Cmax.empty();
    }
    if (hasCmax)
    {
        clusters_.reset(new clusterFraction(curves, phiD));
    }
}


const char* Foam::suspensionAnalysis::studyAnalysis::name
(
    const phiDMethod m
)
{
    return m == phiDMethod::divergence ? "divergence"
        : m == phiDMethod::curvature ? "curvature" : "automatic";
}


std::string Foam::suspensionAnalysis::studyAnalysis::notFound() const
{
    if (found())
    {
        return "";
    }
    if (phiDAsked_ == phiDMethod::curvature)
    {
        return "by the curvature: " + transition_.note();
    }
    if (phiDAsked_ == phiDMethod::divergence)
    {
        return "by the divergence: " + divergence_->note();
    }
    return "by the curvature: " + transition_.note()
      + "; by the divergence: " + divergence_->note();
}


Foam::suspensionAnalysis::studyAnalysis::studyAnalysis
(
    const studySeries& series
)
:
    studyAnalysis(series, options())
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

const Foam::suspensionAnalysis::criticalExponents&
Foam::suspensionAnalysis::studyAnalysis::exponents() const
{
    if (!exponents_)
    {
        throw std::logic_error("studyAnalysis: no phi_d, no exponents");
    }
    return *exponents_;
}


const Foam::suspensionAnalysis::scalingCollapse&
Foam::suspensionAnalysis::studyAnalysis::collapse() const
{
    if (!collapse_)
    {
        throw std::logic_error("studyAnalysis: no exponents, no collapse");
    }
    return *collapse_;
}


Foam::suspensionAnalysis::scalingCollapse::scaling
Foam::suspensionAnalysis::studyAnalysis::scaling(const double Dp) const
{
    const criticalExponents& e = exponents();
    return scalingCollapse::scaling
    {
        phiD_.value, e.eta().beta.value, e.tau().beta.value, Dp
    };
}


// ************************************************************************* //
