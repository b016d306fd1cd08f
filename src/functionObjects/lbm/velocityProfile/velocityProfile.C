/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "velocityProfile.H"
#include "lbmFluid.H"
#include "OFstream.H"
#include "inputChecks.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(velocityProfile, 0);
    addToRunTimeSelectionTable(functionObject, velocityProfile, dictionary);
}
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::velocityProfile::velocityProfile
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    moduleFunctionObject<lbmFluid>(name, runTime),
    writeFile(runTime, name, name, false),
    dir_(2)
{
    read(dict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::velocityProfile::read(const dictionary& dict)
{
    moduleFunctionObject<lbmFluid>::read(dict);
    writeFile::read(dict);

    dir_ = direction
    (
        wordList({"x", "y", "z"}).find
        (
            inputChecks::getChoice(dict, "direction", {"x", "y", "z"}, "z")
        )
    );
    return true;
}


void Foam::functionObjects::velocityProfile::profile
(
    scalarField& h,
    vectorField& U,
    scalarField& rho
) const
{
    const lbmFluid& f = module();
    const labelVector& n = f.domain().localN();
    const labelVector& o = f.domain().offset();

    scalarField rhoCells;
    vectorField UCells;
    f.fields(rhoCells, UCells);

    const label nh = f.domain().n()[dir_];
    h.setSize(nh);
    U.setSize(nh, Zero);
    rho.setSize(nh, 0);

    label c = 0;
    for (label z = 0; z < n.z(); ++z)
    {
        for (label y = 0; y < n.y(); ++y)
        {
            for (label x = 0; x < n.x(); ++x)
            {
                const label k = o[dir_] + (dir_ == 0 ? x : dir_ == 1 ? y : z);
                U[k] += UCells[c];
                rho[k] += rhoCells[c];
                ++c;
            }
        }
    }

    // Plane sums over the processes' blocks
    Pstream::listCombineGather(U, plusEqOp<vector>());
    Pstream::listCombineGather(rho, plusEqOp<scalar>());

    const scalar perPlane = f.domain().nCells()/nh;
    forAll(h, k)
    {
        h[k] = (k + 0.5)*f.units().dx();
        U[k] /= perPlane;
        rho[k] /= perPlane;
    }
}


bool Foam::functionObjects::velocityProfile::execute()
{
    return true;
}


bool Foam::functionObjects::velocityProfile::write()
{
    scalarField h, rho;
    vectorField U;
    profile(h, U, rho);

    if (!Pstream::master())
    {
        return true;
    }
    const fileName dir(baseFileDir()/name()/time_.timeName());
    mkDir(dir);
    OFstream os(dir/(name() + ".dat"));
    os.precision(writePrecision_);

    const word axis(wordList({"x", "y", "z"})[dir_]);
    os  << "# Plane-averaged fluid velocity, module " << moduleName()
        << ", time " << time_.timeName() << nl
        << "# " << axis << " (m)\tUx (m/s)\tUy (m/s)\tUz (m/s)\trho (kg/m^3)"
        << nl;
    forAll(h, k)
    {
        os  << h[k] << tab << U[k].x() << tab << U[k].y() << tab
            << U[k].z() << tab << rho[k] << nl;
    }

    if (log)
    {
        Info<< type() << " " << name() << " wrote " << os.name() << nl
            << endl;
    }
    return true;
}


// ************************************************************************* //
