/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "suspensionStress.H"
#include "lbmDemCoupling.H"
#include "addToRunTimeSelectionTable.H"
#include "inputChecks.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(suspensionStress, 0);
    addToRunTimeSelectionTable(functionObject, suspensionStress, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::suspensionStress::suspensionStress
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    moduleFunctionObject<lbmDemCoupling>(name, runTime),
    writeFile(runTime, name, name, dict),
    walls_(-1),
    gapDir_(-1),
    gammaDot_(0), etaR_(0), muE_(0), Iv_(0),
    stressScale_(1),
    steadyFrom_(0), steadyWindow_(0), steadyTolerance_(0.02),
    steadyTimes_(), steadyEtaR_(),
    steady_(false)
{
    read(dict);

    const lbm::latticeDomain& d = module().fluid().domain();
    OFstream& os = file();
    writeHeader(os, "Plate stresses (Pa) of module " + moduleName());
    if (stressScale_ != 1)
    {
        writeHeader
        (
            os,
            "Physical stresses: the simulated ones times stressScale "
          + Foam::name(stressScale_) + " (Stokes-limit similarity)"
        );
        Info<< type() << " " << name << ": the stresses are mapped to the"
            << " physical point, times " << stressScale_
            << " (Stokes-limit similarity: eta_f and k_n simulated lower by"
            << " 1/" << stressScale_ << ")" << nl;
    }
    writeHeader
    (
        os,
        "tau: traction along the relative plate motion, resisting it > 0;"
        " P: normal stress, pushing on the plate > 0"
    );
    writeCommented(os, "Time");
    for (const label wi : walls_)
    {
        const word& w = d.walls()[wi].name;
        for (const char* part : {"tauFluid", "tauContact", "tauLub", "tau",
            "PFluid", "PContact", "PLub", "P"})
        {
            writeTabbed(os, w + "_" + part);
        }
    }
    for (const char* c : {"gammaDot", "eta_r", "mu_e", "I_v"})
    {
        writeTabbed(os, c);
    }
    os  << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::suspensionStress::read(const dictionary& dict)
{
    moduleFunctionObject<lbmDemCoupling>::read(dict);
    writeFile::read(dict);

    const lbm::latticeDomain& d = module().fluid().domain();
    for (label dir = 0; dir < 3; ++dir)
    {
        if (d.faceWall(2*dir) >= 0 && d.faceWall(2*dir + 1) >= 0)
        {
            gapDir_ = dir;
            walls_[0] = d.faceWall(2*dir);
            walls_[1] = d.faceWall(2*dir + 1);
        }
    }
    if (gapDir_ < 0)
    {
        FatalIOErrorInFunction(dict)
            << "suspensionStress needs plates: walls on both faces of one"
            << " direction of the fluid box" << exit(FatalIOError);
    }
    stressScale_ = inputChecks::getScalarOrDefault
    (
        dict, "stressScale", 1, 0, GREAT, true,
        "Physical over simulated stress (Stokes-limit similarity)"
    );
    const dictionary& sd = dict.subOrEmptyDict("steadyState");
    steadyWindow_ = inputChecks::getScalarOrDefault
    (
        sd, "window", 0, 0, GREAT, false,
        "Time window (s) of the steady-state test; 0: run to the end"
    );
    steadyFrom_ = inputChecks::getScalarOrDefault(sd, "from", 0, 0, GREAT);
    steadyTolerance_ = inputChecks::getScalarOrDefault
    (
        sd, "tolerance", 0.02, 0, 1, true,
        "Relative change of the window mean of eta_r accepted as steady"
    );
    return true;
}


bool Foam::functionObjects::suspensionStress::execute()
{
    const lbmDemCoupling& c = module();
    const lbmFluid& fluid = c.fluid();
    const demParticles& particles = c.particles();
    const lbm::latticeDomain& d = fluid.domain();

    const vector Urel = d.walls()[walls_[1]].U - d.walls()[walls_[0]].U;
    const scalar H = fluid.units().dx()*d.n()[gapDir_];
    const vector e = mag(Urel) > VSMALL ? Urel/mag(Urel) : vector(1, 0, 0);

    for (label k = 0; k < 2; ++k)
    {
        const label wi = walls_[k];
        const label face = d.walls()[wi].face;
        const scalar A = fluid.wallArea(wi);
        vector n(Zero);
        n[gapDir_] = (face % 2 ? 1 : -1);

        // The DEM wall on the same face
        label pw = -1;
        forAll(particles.domain().walls(), j)
        {
            if (particles.domain().walls()[j].face == face)
            {
                pw = j;
            }
        }

        const vector forces[3] =
        {
            fluid.wallForce(wi),
            pw >= 0 ? particles.wallForce(pw) : vector::zero,
            c.lubricationWallForce(wi)
        };

        // The top plate (moving +e relative to the bottom) is resisted by
        // a force along -e; the bottom plate by one along +e
        const scalar sign = (k == 1 ? -1 : 1);
        parts& p = plates_[k];
        p.tau[3] = 0;
        p.P[3] = 0;
        for (label part = 0; part < 3; ++part)
        {
            p.tau[part] = sign*(forces[part] & e)/A;
            p.P[part] = (forces[part] & n)/A;
            p.tau[3] += p.tau[part];
            p.P[3] += p.P[part];
        }
    }

    const scalar mu = fluid.units().nu()*fluid.units().rho();
    const scalar tau = 0.5*(plates_[0].tau[3] + plates_[1].tau[3]);
    const scalar Pp =
        0.5
       *(
            plates_[0].P[1] + plates_[0].P[2]
          + plates_[1].P[1] + plates_[1].P[2]
        );

    gammaDot_ = mag(Urel)/H;
    etaR_ = gammaDot_ > 0 ? tau/(mu*gammaDot_) : 0;
    muE_ = mag(Pp) > VSMALL ? tau/Pp : 0;
    Iv_ = mag(Pp) > VSMALL ? mu*gammaDot_/Pp : 0;

    // The ratios are the same for the simulated and the physical point;
    // the stresses are reported for the physical one
    if (stressScale_ != 1)
    {
        for (parts& p : plates_)
        {
            for (scalar& s : p.tau) { s *= stressScale_; }
            for (scalar& s : p.P) { s *= stressScale_; }
        }
    }

    checkSteadyState();

    return true;
}


void Foam::functionObjects::suspensionStress::checkSteadyState()
{
    const scalar t = time_.value();
    if (steadyWindow_ <= 0 || steady_ || t < steadyFrom_)
    {
        return;
    }
    steadyTimes_.append(t);
    steadyEtaR_.append(etaR_);
    if (t < steadyFrom_ + 2*steadyWindow_)
    {
        return;
    }

    scalar a = 0, b = 0;
    label na = 0, nb = 0;
    forAll(steadyTimes_, i)
    {
        if (steadyTimes_[i] > t - steadyWindow_)
        {
            a += steadyEtaR_[i];
            ++na;
        }
        else if (steadyTimes_[i] > t - 2*steadyWindow_)
        {
            b += steadyEtaR_[i];
            ++nb;
        }
    }
    if (na < 5 || nb < 5)
    {
        return;
    }
    a /= na;
    b /= nb;
    if (mag(a - b) < steadyTolerance_*mag(a))
    {
        steady_ = true;
        Info<< nl << type() << " " << name() << ": steady state reached at"
            << " t = " << t << " s (strain " << t*gammaDot_ << "): the mean"
            << " eta_r of the last window, " << a << ", is within "
            << steadyTolerance_ << " of the window before, " << b
            << "; stopping" << nl << endl;
        time_.stopAt(Time::stopAtControls::saWriteNow);
    }
}


bool Foam::functionObjects::suspensionStress::write()
{
    OFstream& os = file();
    writeCurrentTime(os);
    for (const parts& p : plates_)
    {
        for (const scalar s : p.tau) { os << tab << s; }
        for (const scalar s : p.P) { os << tab << s; }
    }
    os  << tab << gammaDot_ << tab << etaR_ << tab << muE_ << tab << Iv_
        << endl;

    if (log)
    {
        Info<< type() << " " << name() << ": tau "
            << 0.5*(plates_[0].tau[3] + plates_[1].tau[3]) << " Pa, eta_r "
            << etaR_ << nl << endl;
    }
    return true;
}


// ************************************************************************* //
