/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "bulkShearRate.H"
#include "demParticles.H"
#include "inputChecks.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(bulkShearRate, 0);
    addToRunTimeSelectionTable(functionObject, bulkShearRate, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::functionObjects::bulkShearRate::writeFileHeader(Ostream& os) const
{
    writeHeader
    (
        os,
        "Shear rate in the middle " + Foam::name(bulkFraction_)
      + " of the gap, particles of module " + moduleName()
    );
    writeHeader
    (
        os,
        "gammaDot: imposed by the plates (1/s); gammaDotBulk: least-squares"
        " slope of the particles' velocity; shearRatio = gammaDotBulk/gammaDot;"
        " plugVelocity: their mean velocity relative to the plates' mean, over"
        " |U_top - U_bottom|; nBulk: particles sampled; means since the"
        " previous line"
    );
    writeCommented(os, "Time");
    writeTabbed(os, "gammaDot");
    writeTabbed(os, "gammaDotBulk");
    writeTabbed(os, "shearRatio");
    writeTabbed(os, "plugVelocity");
    writeTabbed(os, "nBulk");
    os  << endl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::bulkShearRate::bulkShearRate
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    demFunctionObject(name, runTime, dict),
    bulkFraction_(0.5),
    gap_(-1),
    e_(Zero),
    Ubottom_(Zero),
    Utop_(Zero)
{
    read(dict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::bulkShearRate::read(const dictionary& dict)
{
    demFunctionObject::read(dict);

    bulkFraction_ = inputChecks::getScalarOrDefault
    (
        dict, "bulkFraction", 0.5, 0, 1, true
    );

    const boxDomain& d = module().domain();
    gap_ = d.gapDirection();
    if (gap_ < 0)
    {
        FatalIOErrorInFunction(d.dict())
            << "Function object " << name() << " (bulkShearRate) needs walls"
            << " on both faces of one direction (the plates of a shear cell);"
            << " the box of module " << moduleName() << " has none" << nl
            << exit(FatalIOError);
    }
    Ubottom_ = d.walls()[d.faceWall(2*gap_)].U;
    Utop_ = d.walls()[d.faceWall(2*gap_ + 1)].U;
    const vector dU(Utop_ - Ubottom_);
    if (mag(dU) < VSMALL)
    {
        FatalIOErrorInFunction(d.dict())
            << "Function object " << name() << " (bulkShearRate): the walls "
            << d.walls()[d.faceWall(2*gap_)].name << " and "
            << d.walls()[d.faceWall(2*gap_ + 1)].name
            << " have the same velocity " << Utop_
            << "; it needs plates moving relative to each other" << nl
            << exit(FatalIOError);
    }
    e_ = dU/mag(dU);

    return true;
}


Foam::scalarList Foam::functionObjects::bulkShearRate::sample() const
{
    const dem::particleCloud& c = module().allParticles();
    const scalar H = module().domain().L()[gap_];
    const scalar zLow = 0.5*(1 - bulkFraction_)*H;
    const scalar zHigh = H - zLow;

    // Volume-weighted moments of height z and velocity u along e
    scalar sw = 0, sz = 0, su = 0;
    label n = 0;
    for (label i = 0; i < c.size(); ++i)
    {
        const scalar z = c.x[i][gap_];
        if (z >= zLow && z <= zHigh)
        {
            const scalar w = pow3(c.radius[i]);
            sw += w;
            sz += w*z;
            su += w*(c.v[i] & e_);
            ++n;
        }
    }

    const scalar dU = mag(Utop_ - Ubottom_);
    const scalar gammaDot = dU/H;
    // No slope without two heights in the middle: not a number, not 0 (a
    // ratio of 0 would read as a plug)
    scalar slope = std::nan(""), plug = std::nan("");
    if (n > 0)
    {
        const scalar zMean = sz/sw;
        const scalar uMean = su/sw;
        scalar szz = 0, szu = 0;
        for (label i = 0; i < c.size(); ++i)
        {
            const scalar z = c.x[i][gap_];
            if (z >= zLow && z <= zHigh)
            {
                const scalar w = pow3(c.radius[i]);
                szz += w*sqr(z - zMean);
                szu += w*(z - zMean)*((c.v[i] & e_) - uMean);
            }
        }
        // (heights within 1e-9 H of each other are one: their spread is
        // round-off of the mean)
        if (szz > sw*sqr(1e-9*H))
        {
            slope = szu/szz;
        }
        plug = (uMean - (0.5*(Utop_ + Ubottom_) & e_))/dU;
    }

    return scalarList({gammaDot, slope, slope/gammaDot, plug, scalar(n)});
}


bool Foam::functionObjects::bulkShearRate::write()
{
    writeMeans
    (
        {"gammaDot", "gammaDotBulk", "shearRatio", "plugVelocity", "nBulk"}
    );
    return true;
}


// ************************************************************************* //
