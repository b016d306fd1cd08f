/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "momentumBalance.H"
#include "lbmDemCoupling.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(momentumBalance, 0);
    addToRunTimeSelectionTable(functionObject, momentumBalance, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::momentumBalance::momentumBalance
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    moduleFunctionObject<lbmDemCoupling>(name, runTime),
    writeFile(runTime, name, name, dict),
    fluid_(Zero),
    particles_(Zero)
{
    read(dict);
    OFstream& os = file();
    writeHeader(os, "Momentum (kg m/s) of module " + moduleName());
    writeCommented(os, "Time");
    for (const char* c :
    {
        "fluid_x", "fluid_y", "fluid_z", "particles_x", "particles_y",
        "particles_z", "total_x", "total_y", "total_z"
    })
    {
        writeTabbed(os, c);
    }
    os  << endl;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::momentumBalance::read(const dictionary& dict)
{
    moduleFunctionObject<lbmDemCoupling>::read(dict);
    writeFile::read(dict);
    return true;
}


bool Foam::functionObjects::momentumBalance::execute()
{
    return true;
}


bool Foam::functionObjects::momentumBalance::write()
{
    const lbmDemCoupling& c = module();

    scalarField rho;
    vectorField U;
    c.fluid().fields(rho, U);
    const scalar dV = pow3(c.fluid().units().dx());
    fluid_ = Zero;
    forAll(rho, i)
    {
        fluid_ += rho[i]*U[i];
    }
    reduce(fluid_, sumOp<vector>());
    fluid_ *= dV;

    // (split: the own particles, summed over the processes)
    const dem::particleCloud& cloud = c.particles().cloud();
    particles_ = Zero;
    for (label i = 0; i < c.particles().solver().nOwned(); ++i)
    {
        particles_ += cloud.mass[i]*cloud.v[i];
    }
    if (c.particles().split())
    {
        reduce(particles_, sumOp<vector>());
    }

    OFstream& os = file();
    writeCurrentTime(os);
    // With the slaved fluid implicit, the momentum the spheres gave to the
    // fluid slaved to them in the last step returns with the next step's
    // force: until then it is counted apart
    const vector total = fluid_ + particles_ + c.outstandingMomentum();
    for (const vector& v : {fluid_, particles_, total})
    {
        os  << tab << v.x() << tab << v.y() << tab << v.z();
    }
    os  << endl;
    return true;
}


// ************************************************************************* //
