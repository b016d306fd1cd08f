/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "wallStress.H"
#include "inputChecks.H"
#include "lbmFluid.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(wallStress, 0);
    addToRunTimeSelectionTable(functionObject, wallStress, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::functionObjects::wallStress::writeFileHeader(Ostream& os) const
{
    const lbmFluid& f = module();
    writeHeader(os, "Wall stress of module " + moduleName() + " (Pa)");
    writeHeader
    (
        os,
        "t = tangential traction on the wall, n = normal stress (positive:"
        " fluid pushes on the wall)"
    );
    writeCommented(os, "Time");
    for (const label wi : walls_)
    {
        const word& w = f.domain().walls()[wi].name;
        writeTabbed(os, w + "_tx");
        writeTabbed(os, w + "_ty");
        writeTabbed(os, w + "_tz");
        writeTabbed(os, w + "_n");
    }
    os  << endl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::wallStress::wallStress
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    moduleFunctionObject<lbmFluid>(name, runTime),
    writeFile(runTime, name, name, dict),
    walls_(),
    tangential_(),
    normal_()
{
    read(dict);
    writeFileHeader(file());
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::wallStress::read(const dictionary& dict)
{
    moduleFunctionObject<lbmFluid>::read(dict);
    writeFile::read(dict);

    const lbmFluid& f = module();

    const auto& all = f.domain().walls();
    if (dict.found("walls"))
    {
        const wordList names(inputChecks::getList<wordList>(dict, "walls"));
        walls_.setSize(names.size());
        forAll(names, i)
        {
            walls_[i] = f.domain().findWall(names[i]);
            if (walls_[i] < 0)
            {
                wordList valid(all.size());
                forAll(all, wi)
                {
                    valid[wi] = all[wi].name;
                }
                FatalIOErrorInFunction(dict)
                    << "Unknown wall " << names[i] << " in 'walls'" << nl
                    << "    Walls of module " << moduleName() << ": " << valid
                    << exit(FatalIOError);
            }
        }
    }
    else
    {
        walls_ = identity(all.size());
    }

    tangential_.setSize(walls_.size(), Zero);
    normal_.setSize(walls_.size(), 0);

    return true;
}


bool Foam::functionObjects::wallStress::execute()
{
    const lbmFluid& f = module();

    forAll(walls_, i)
    {
        const label wi = walls_[i];
        const label face = f.domain().walls()[wi].face;

        // Outward normal of the fluid at the wall
        vector n(Zero);
        n[face/2] = (face % 2 ? 1 : -1);

        const vector traction = f.wallForce(wi)/f.wallArea(wi);
        normal_[i] = traction & n;
        tangential_[i] = traction - normal_[i]*n;
    }

    return true;
}


bool Foam::functionObjects::wallStress::write()
{
    const lbmFluid& f = module();

    if (log)
    {
        Info<< type() << " " << name() << " write:" << nl;
    }

    writeCurrentTime(file());
    forAll(walls_, i)
    {
        file()
            << tab << tangential_[i].x() << tab << tangential_[i].y()
            << tab << tangential_[i].z() << tab << normal_[i];

        if (log)
        {
            Info<< "    " << f.domain().walls()[walls_[i]].name
                << ": tangential " << tangential_[i] << " Pa, normal "
                << normal_[i] << " Pa" << nl;
        }
    }
    file() << endl;

    if (log)
    {
        Info<< endl;
    }

    return true;
}


// ************************************************************************* //
