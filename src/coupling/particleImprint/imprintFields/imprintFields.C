/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "imprintFields.H"
#include <algorithm>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::coupling::imprintFields::imprintFields
(
    const lbm::latticeGrid& grid,
    const bool periodicX,
    const weighting w,
    const scalar tau
)
:
    grid_(grid),
    periodicX_(periodicX),
    weighting_(w),
    tau_(tau),
    planeSums_(),
    partForce_(),
    partTorque_(),
    partSlaved_(),
    partSlavedR2_()
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::coupling::imprintFields::prepare
(
    const int nThreads,
    const label nParts
)
{
    partForce_.resize(nParts);
    partTorque_.resize(nParts);
    partSlaved_.resize(nParts);
    partSlavedR2_.resize(nParts);

    const std::size_t nSums = 4*std::size_t(grid_.nx)*grid_.ny;
    planeSums_.resize(std::max(int(planeSums_.size()), nThreads));
    for (std::vector<double>& ps : planeSums_)
    {
        ps.resize(nSums, 0.0);
    }
}


void Foam::coupling::imprintFields::coverPlane
(
    sphereCover& cover,
    const int kk,
    double* sums
) const
{
    const vectorField& x = cover.x();
    const vectorField& v = cover.v();
    const vectorField& omega = cover.omega();
    cover.coverPlane
    (
        kk,
        [&](const planePart& part, const rowSpan& row, const scalar* gRow)
        {
            const label p = part.particle;
            addRow(part, row, gRow, x[p], v[p], omega[p], sums);
        }
    );
}


void Foam::coupling::imprintFields::sumParts
(
    const std::vector<label>& partStart,
    vectorField& force,
    vectorField& torque,
    const bool accumulate
) const
{
    const label n = label(partStart.size()) - 1;
    force.setSize(n);
    torque.setSize(n);

    #pragma omp parallel for schedule(static)
    for (label p = 0; p < n; ++p)
    {
        vector fp(accumulate ? force[p] : Zero);
        vector tp(accumulate ? torque[p] : Zero);
        for (label q = partStart[p]; q < partStart[p + 1]; ++q)
        {
            fp += partForce_[q];
            tp += partTorque_[q];
        }
        force[p] = fp;
        torque[p] = tp;
    }
}


void Foam::coupling::imprintFields::sumSlaved
(
    const std::vector<label>& partStart,
    scalarField& volume,
    scalarField& moment,
    const bool accumulate
) const
{
    const label n = label(partStart.size()) - 1;
    volume.setSize(n);
    moment.setSize(n);
    for (label p = 0; p < n; ++p)
    {
        scalar v = accumulate ? volume[p] : 0;
        scalar m = accumulate ? moment[p] : 0;
        for (label q = partStart[p]; q < partStart[p + 1]; ++q)
        {
            v += partSlaved_[q];
            m += partSlavedR2_[q];
        }
        volume[p] = v;
        moment[p] = m;
    }
}


// ************************************************************************* //
