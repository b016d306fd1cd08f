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
    transition_(series.curves(), opts.nSide, opts.useBend)
{
    const std::vector<flowCurve>& curves = series_.curves();
    for (const flowCurve& c : curves)
    {
        fits_.push_back
        (
            herschelBulkley(c.gammaDot, c.tau, c.tauErr, opts.hb)
        );
    }
    if (!transition_.found())
    {
        return;
    }

    const estimate& phiD = transition_.phiD();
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
        transition_.phiD().value, e.eta().beta.value, e.tau().beta.value, Dp
    };
}


// ************************************************************************* //
