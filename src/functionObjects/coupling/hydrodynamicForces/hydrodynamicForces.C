/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "hydrodynamicForces.H"
#include "lbmDemCoupling.H"
#include "SubField.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(hydrodynamicForces, 0);
    addToRunTimeSelectionTable(functionObject, hydrodynamicForces, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::hydrodynamicForces::hydrodynamicForces
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    moduleFunctionObject<lbmDemCoupling>(name, runTime),
    writeFile(runTime, name, name, dict, !functionObject::postProcess),
    force_(Zero), torque_(Zero), U_(Zero), v_(Zero), omega_(Zero), x_(Zero),
    warnedPostProcess_(false)
{
    read(dict);
    if (functionObject::postProcess)
    {
        return;     // nothing to measure, no file (see execute)
    }
    OFstream& os = file();
    writeHeader(os, "Hydrodynamic forces of module " + moduleName());
    writeCommented(os, "Time");
    for (const char* c :
    {
        "Fx", "Fy", "Fz", "Tx", "Ty", "Tz", "Ux", "Uy", "Uz",
        "vx", "vy", "vz", "wx", "wy", "wz", "x", "y", "z"
    })
    {
        writeTabbed(os, c);
    }
    os  << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::vector Foam::functionObjects::hydrodynamicForces::superficialVelocity
(
    const lbmDemCoupling& c
)
{
    const lbmFluid& f = c.fluid();
    scalarField rho;
    vectorField U;
    f.fields(rho, U);

    const scalarField gamma(c.solidFraction());
    vector sum(Zero);
    forAll(U, cell)
    {
        sum += (1 - gamma[cell])*U[cell];
    }
    reduce(sum, sumOp<vector>());
    return sum/f.domain().nCells();
}


bool Foam::functionObjects::hydrodynamicForces::read(const dictionary& dict)
{
    moduleFunctionObject<lbmDemCoupling>::read(dict);
    writeFile::read(dict);
    return true;
}


bool Foam::functionObjects::hydrodynamicForces::execute()
{
    // The forces and the covered fractions exist only while the coupling
    // steps; written states hold neither
    if (functionObject::postProcess)
    {
        if (!warnedPostProcess_)
        {
            WarningInFunction
                << type() << " " << name() << ": hydrodynamic forces are "
                << "measured during the run only (they come from the "
                << "collision of each step); nothing written with "
                << "-postProcess" << endl;
            warnedPostProcess_ = true;
        }
    }
    return true;
}


void Foam::functionObjects::hydrodynamicForces::measure()
{
    const lbmDemCoupling& c = module();
    U_ = superficialVelocity(c);

    // The own particles (split: then summed over the processes)
    const dem::particleCloud& cloud = c.particles().cloud();
    const label nOwn = c.particles().solver().nOwned();
    force_ = sum(SubField<vector>(c.hydrodynamicForce(), c.nForced()));
    torque_ = sum(SubField<vector>(c.hydrodynamicTorque(), c.nForced()));
    v_ = sum(SubField<vector>(cloud.v, nOwn));
    omega_ = sum(SubField<vector>(cloud.omega, nOwn));
    x_ = sum(SubField<vector>(cloud.x, nOwn));
    label n = nOwn;
    if (c.particles().split())
    {
        for (vector* s : {&force_, &torque_, &v_, &omega_, &x_})
        {
            reduce(*s, sumOp<vector>());
        }
        reduce(n, sumOp<label>());
    }
    n = max(n, label(1));
    v_ /= n;
    omega_ /= n;
    x_ /= n;
}


bool Foam::functionObjects::hydrodynamicForces::write()
{
    if (functionObject::postProcess)
    {
        return true;
    }

    measure();
    OFstream& os = file();
    writeCurrentTime(os);
    for (const vector* v : {&force_, &torque_, &U_, &v_, &omega_, &x_})
    {
        os  << tab << v->x() << tab << v->y() << tab << v->z();
    }
    os  << endl;

    if (log)
    {
        Info<< type() << " " << name() << ": force " << force_
            << " N, torque " << torque_ << " N m, superficial U " << U_
            << " m/s" << nl << endl;
    }
    return true;
}


// ************************************************************************* //
