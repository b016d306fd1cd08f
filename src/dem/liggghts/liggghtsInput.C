/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "liggghtsInput.H"
#include "linear.H"
#include "OFstream.H"
#include "OSspecific.H"

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::dem::liggghtsInput::liggghtsInput(const demSolver& solver)
:
    solver_(solver),
    gammaN_(1 + solver.domain().walls().size(), Zero)
{
    typedef contactModels::linear linearModel;
    const linearModel* lin = dynamic_cast<const linearModel*>(&solver.model());
    if (!lin)
    {
        FatalErrorInFunction
            << "The LIGGGHTS input is written for the linear contact model"
            << " only (hooke/stiffness); the case uses "
            << solver.model().dict().get<word>("type") << exit(FatalError);
    }

    const particleCloud& c = solver.cloud();
    scalar mMin = GREAT, mMax = 0;
    for (const scalar m : c.mass)
    {
        mMin = min(mMin, m);
        mMax = max(mMax, m);
    }

    auto gamma = [&](const typename linearModel::params& p, const scalar meff)
    {
        if (p.damping == "gammaN")
        {
            return p.dampingValue;
        }
        if (mMax > mMin*(1 + 1e-12))
        {
            FatalErrorInFunction
                << "LIGGGHTS hooke/stiffness has one mass-scaled damping"
                << " gamma_n per type pair, but the contact model gives the"
                << " damping as " << p.damping << " (the same e for every"
                << " pair), which for polydisperse particles needs a gamma_n"
                << " per pair." << nl
                << "    For a comparison give the damping as gammaN (1/s)"
                << " in contactModel" << exit(FatalError);
        }
        return p.dampSqrt*std::sqrt(meff)/meff;
    };

    const scalar m = (c.size() ? c.mass[0] : 1);
    gammaN_(0, 0) = gamma(lin->pairParams(), m/2);
    forAll(solver.domain().walls(), wi)
    {
        const scalar g = gamma(lin->wallParams(wi), m);
        gammaN_(0, wi + 1) = gammaN_(wi + 1, 0) = g;
        gammaN_(wi + 1, wi + 1) = g;
    }
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

const Foam::dem::contactModels::linear&
Foam::dem::liggghtsInput::linearContact() const
{
    return dynamic_cast<const contactModels::linear&>(solver_.model());
}


void Foam::dem::liggghtsInput::writeData(const fileName& file) const
{
    const boxDomain& d = solver_.domain();
    const particleCloud& c = solver_.cloud();
    const label nTypes = 1 + d.walls().size();
    const label n = c.size();

    // Particles in id order (LIGGGHTS ids from 1)
    labelList at(n);
    forAll(c.id, i)
    {
        at[c.id[i]] = i;
    }
    OFstream os(file);
    os.precision(17);
    os  << "LIGGGHTS data file written by lbmDemFoam" << nl << nl
        << n << " atoms" << nl
        << nTypes << " atom types" << nl << nl
        << "0 " << d.L().x() << " xlo xhi" << nl
        << "0 " << d.L().y() << " ylo yhi" << nl
        << "0 " << d.L().z() << " zlo zhi" << nl << nl
        << "Atoms" << nl << nl;
    forAll(at, k)
    {
        const label i = at[k];
        os  << k + 1 << " 1 " << 2*c.radius[i] << " " << solver_.rho()
            << " " << c.x[i].x() << " " << c.x[i].y() << " "
            << c.x[i].z() << nl;
    }
    os  << nl << "Velocities" << nl << nl;
    forAll(at, k)
    {
        const label i = at[k];
        os  << k + 1 << " " << c.v[i].x() << " " << c.v[i].y() << " "
            << c.v[i].z() << " " << c.omega[i].x() << " "
            << c.omega[i].y() << " " << c.omega[i].z() << nl;
    }
}


void Foam::dem::liggghtsInput::writeProperties
(
    Ostream& os,
    const bool rolling
) const
{
    const contactModels::linear& lin = linearContact();
    const label nTypes = 1 + solver_.domain().walls().size();

    // Per type pair property: particles (1), walls (2, ...)
    auto pairParams = [&](const label a, const label b)
    {
        const label w = max(a, b) - 1;
        return w < 0 ? lin.pairParams() : lin.wallParams(w);
    };
    auto property = [&](const word& name, auto value)
    {
        os  << "fix m_" << name << " all property/global " << name
            << " peratomtypepair " << nTypes;
        for (label a = 0; a < nTypes; ++a)
        {
            for (label b = 0; b < nTypes; ++b)
            {
                os  << " " << value(a, b);
            }
        }
        os  << nl;
    };

    property("kn", [&](label a, label b) { return pairParams(a, b).kn; });
    property("kt", [&](label a, label b) { return pairParams(a, b).kt; });
    property("gamman", [&](label a, label b) { return gammaN_(a, b); });
    property
    (
        "gammat",
        [&](label a, label b) { return pairParams(a, b).gtRatio*gammaN_(a, b); }
    );
    property
    (
        "coefficientFriction",
        [&](label a, label b) { return pairParams(a, b).mu; }
    );
    if (rolling)
    {
        property
        (
            "coefficientRollingFriction",
            [&](label a, label b) { return pairParams(a, b).muRoll; }
        );
    }
}


void Foam::dem::liggghtsInput::writeWalls
(
    Ostream& os,
    const string& model,
    const string& modelSettings,
    const bool timing
) const
{
    const boxDomain& d = solver_.domain();

    forAll(d.walls(), wi)
    {
        const boxDomain::wall& w = d.walls()[wi];
        const label a = w.axis();
        os  << "fix wall_" << w.name.c_str() << " all wall/gran "
            << model.c_str() << " primitive type " << wi + 2 << " "
            << boxDomain::directionNames[a].c_str() << "plane "
            << d.wallPosition(wi);
        if (mag(w.U) > 0)
        {
            label k = -1;
            for (direction q = 0; q < 3; ++q)
            {
                if (mag(w.U[q]) > 0)
                {
                    if (k >= 0)
                    {
                        FatalErrorInFunction
                            << "Wall " << w.name << " moves in two directions"
                            << " " << w.U << "; LIGGGHTS 'shear' takes one"
                            << exit(FatalError);
                    }
                    k = q;
                }
            }
            os  << " shear " << boxDomain::directionNames[k].c_str() << " "
                << w.U[k];
        }
        os  << (timing ? "" : " store_force yes") << " "
            << modelSettings.c_str() << nl;
    }
}


void Foam::dem::liggghtsInput::writeOutputs
(
    Ostream& os,
    const settings& s
) const
{
    os  << "compute cont all contact/atom" << nl
        << "compute csum all reduce sum c_cont" << nl;
    string columns;
    for (const boxDomain::wall& w : solver_.domain().walls())
    {
        const word id("wall_" + w.name);
        os  << "compute f_" << w.name.c_str() << " all reduce sum f_force_"
            << id.c_str() << "[1] f_force_" << id.c_str() << "[2] f_force_"
            << id.c_str() << "[3]" << nl;
        for (const char* k : {"[1]", "[2]", "[3]"})
        {
            columns += " c_f_" + w.name + k;
        }
    }
    columns += " c_csum";
    os  << "fix plates all ave/time " << s.sampleInterval << " "
        << max(label(1), s.writeInterval/s.sampleInterval) << " "
        << s.writeInterval << columns.c_str()
        << " file liggghts_plates.dat" << nl;

    if (s.track.size())
    {
        string line("\"${step}");
        for (const label id : s.track)
        {
            const word k(Foam::name(id + 1));
            for (const char* q : {"x", "y", "z", "vx", "vy", "vz",
                                  "omegax", "omegay", "omegaz"})
            {
                os  << "variable t" << q << k.c_str() << " equal "
                    << q << "[" << k.c_str() << "]" << nl;
                line += string(" ${t") + q + k + "}";
            }
        }
        line += "\"";
        os  << "variable step equal step" << nl
            << "fix track all print 1 " << line.c_str()
            << " file liggghts_track.dat screen no" << nl;
    }
}


void Foam::dem::liggghtsInput::writeScript
(
    const fileName& file,
    const settings& s
) const
{
    const contactModels::linear& lin = linearContact();
    const boxDomain& d = solver_.domain();

    const auto& pp = lin.pairParams();
    bool tangentialDamping = pp.gtRatio > 0;
    bool rolling = pp.muRoll > 0;
    forAll(d.walls(), wi)
    {
        tangentialDamping = tangentialDamping || lin.wallParams(wi).gtRatio > 0;
        rolling = rolling || lin.wallParams(wi).muRoll > 0;
    }

    string model
    (
        "model hooke/stiffness tangential history"
    );
    if (rolling)
    {
        model += " rolling_friction cdt";
    }
    // Model settings follow the wall arguments in fix wall/gran
    const string modelSettings
    (
        string("tangential_damping ") + (tangentialDamping ? "on" : "off")
      + " limitForce " + (lin.clipNormalForce() ? "on" : "off")
    );

    OFstream os(file);
    os.precision(12);
    os  << "# LIGGGHTS input written by lbmDemFoam (the same set-up as the"
        << " case)" << nl
        << "atom_style sphere" << nl
        << "atom_modify map array" << nl
        << "boundary";
    for (direction k = 0; k < 3; ++k)
    {
        os  << (d.periodic(k) ? " p" : " f");
    }
    os  << nl
        << "newton off" << nl
        << "communicate single vel yes" << nl
        << "units si" << nl
        << "read_data data.lmp" << nl
        << "neighbor " << solver_.neighbours().skin() << " bin" << nl
        << "neigh_modify delay 0" << nl << nl;

    writeProperties(os, rolling);

    os  << nl << "pair_style gran " << model.c_str() << " "
        << modelSettings.c_str() << nl
        << "pair_coeff * *" << nl
        << "timestep " << solver_.deltaT() << nl
        << "fix integr all nve/sphere" << nl;

    writeWalls(os, model, modelSettings, s.timing);

    os  << nl << "thermo " << s.thermoInterval << nl;

    if (!s.timing)
    {
        writeOutputs(os, s);
    }

    os  << "thermo_style custom step atoms ke" << nl;
    if (s.warmupSteps > 0)
    {
        os  << "run " << s.warmupSteps << nl;
    }
    os  << "run " << s.nSteps << nl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

void Foam::dem::liggghtsInput::write
(
    const fileName& dir,
    const settings& s
) const
{
    mkDir(dir);
    writeData(dir/"data.lmp");
    writeScript(dir/"in.lmp", s);
}


// ************************************************************************* //
