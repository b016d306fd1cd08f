/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "particleTrack.H"
#include "demParticles.H"
#include "inputChecks.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(particleTrack, 0);
    addToRunTimeSelectionTable(functionObject, particleTrack, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::functionObjects::particleTrack::writeFileHeader(Ostream& os) const
{
    writeHeader(os, "Particles of module " + moduleName() + " (SI units)");
    writeCommented(os, "Time");
    for (const label id : ids_)
    {
        const word p(Foam::name(id) + "_");
        for (const char* q : {"x", "y", "z", "Ux", "Uy", "Uz",
                              "omegax", "omegay", "omegaz"})
        {
            writeTabbed(os, p + q);
        }
    }
    os  << endl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::particleTrack::particleTrack
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    demFunctionObject(name, runTime, dict),
    ids_()
{
    read(dict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::particleTrack::read(const dictionary& dict)
{
    demFunctionObject::read(dict);
    ids_ = inputChecks::getList<labelList>(dict, "ids", "Particle ids to track");
    const label n = module().solver().nParticles();
    for (const label id : ids_)
    {
        if (id < 0 || id >= n)
        {
            inputChecks::fatal
            (
                dict, "ids",
                "Particle id " + Foam::name(id) + " is out of range: the"
                " module has ids 0 to " + Foam::name(n - 1)
            );
        }
    }
    return true;
}


Foam::scalarList Foam::functionObjects::particleTrack::sample() const
{
    const dem::particleCloud& c = module().allParticles();

    labelList at(c.size());
    forAll(c.id, i)
    {
        at[c.id[i]] = i;
    }

    scalarList values;
    for (const label id : ids_)
    {
        const label i = at[id];
        for (const vector& q : {c.x[i], c.v[i], c.omega[i]})
        {
            values.append(q.x());
            values.append(q.y());
            values.append(q.z());
        }
    }
    return values;
}


bool Foam::functionObjects::particleTrack::write()
{
    // The values of this step (takeMeans samples when nothing was added)
    wordList names;
    for (const label id : ids_)
    {
        for (const char* q : {"_x", "_y", "_z", "_Ux", "_Uy", "_Uz",
                              "_omegax", "_omegay", "_omegaz"})
        {
            names.append(Foam::name(id) + q);
        }
    }
    writeMeans(names);
    return true;
}


// ************************************************************************* //
