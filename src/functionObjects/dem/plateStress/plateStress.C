/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "plateStress.H"
#include "inputChecks.H"
#include "demParticles.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(plateStress, 0);
    addToRunTimeSelectionTable(functionObject, plateStress, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::functionObjects::plateStress::writeFileHeader(Ostream& os) const
{
    const boxDomain& d = module().domain();
    writeHeader
    (
        os,
        "Contact stress on the walls of module " + moduleName() + " (Pa)"
    );
    writeHeader
    (
        os,
        "t = tangential traction on the wall, n = normal stress (positive:"
        " particles push on the wall); means since the previous line"
    );
    writeCommented(os, "Time");
    for (const label wi : walls_)
    {
        const word& w = d.walls()[wi].name;
        writeTabbed(os, w + "_tx");
        writeTabbed(os, w + "_ty");
        writeTabbed(os, w + "_tz");
        writeTabbed(os, w + "_n");
    }
    os  << endl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::plateStress::plateStress
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    demFunctionObject(name, runTime, dict),
    walls_()
{
    read(dict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::plateStress::read(const dictionary& dict)
{
    demFunctionObject::read(dict);

    const boxDomain& d = module().domain();
    if (dict.found("walls"))
    {
        const wordList names(inputChecks::getList<wordList>(dict, "walls"));
        walls_.setSize(names.size());
        forAll(names, i)
        {
            walls_[i] = d.findWall(names[i]);
            if (walls_[i] < 0)
            {
                wordList valid(d.walls().size());
                forAll(valid, wi)
                {
                    valid[wi] = d.walls()[wi].name;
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
        walls_ = identity(d.walls().size());
    }

    return true;
}


Foam::scalarList Foam::functionObjects::plateStress::sample() const
{
    const demParticles& p = module();
    const boxDomain& d = p.domain();

    scalarList values(4*walls_.size());
    forAll(walls_, i)
    {
        const label wi = walls_[i];
        const boxDomain::wall& w = d.walls()[wi];

        // Outward normal of the particle region at the wall
        vector n(Zero);
        n[w.axis()] = -w.inwardSign();

        const vector traction = p.wallForce(wi)/d.wallArea(wi);
        const scalar normal = traction & n;
        const vector t(traction - normal*n);
        values[4*i] = t.x();
        values[4*i + 1] = t.y();
        values[4*i + 2] = t.z();
        values[4*i + 3] = normal;
    }
    return values;
}


bool Foam::functionObjects::plateStress::write()
{
    const boxDomain& d = module().domain();
    wordList names;
    for (const label wi : walls_)
    {
        for (const char* c : {"_tx", "_ty", "_tz", "_n"})
        {
            names.append(d.walls()[wi].name + c);
        }
    }
    writeMeans(names);
    return true;
}


// ************************************************************************* //
