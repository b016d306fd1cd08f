/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "coordinationNumber.H"
#include "demParticles.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(coordinationNumber, 0);
    addToRunTimeSelectionTable(functionObject, coordinationNumber, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::functionObjects::coordinationNumber::writeFileHeader
(
    Ostream& os
) const
{
    writeHeader(os, "Coordination number of module " + moduleName());
    writeHeader
    (
        os,
        "Z = 2 C/N (particle pairs), Z_wall = (2 C + C_w)/N, x0 = fraction"
        " without contact; means since the previous line"
    );
    writeCommented(os, "Time");
    writeTabbed(os, "Z");
    writeTabbed(os, "Z_wall");
    writeTabbed(os, "pairContacts");
    writeTabbed(os, "wallContacts");
    writeTabbed(os, "x0");
    os  << endl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::coordinationNumber::coordinationNumber
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    demFunctionObject(name, runTime, dict)
{
    read(dict);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::scalarList Foam::functionObjects::coordinationNumber::sample() const
{
    const dem::demSolver& s = module().solver();
    const label n = s.nParticles();

    DynamicList<labelPair> pairs;
    labelList wallContacts;
    s.contacts(pairs, wallContacts);

    labelList count(wallContacts);
    for (const labelPair& p : pairs)
    {
        ++count[p.first()];
        ++count[p.second()];
    }
    label nWall = 0, nNone = 0;
    forAll(count, i)
    {
        nWall += wallContacts[i];
        nNone += (count[i] == 0);
    }

    const scalar N = max(n, 1);
    return scalarList
    ({
        2.0*pairs.size()/N,
        (2.0*pairs.size() + nWall)/N,
        scalar(pairs.size()),
        scalar(nWall),
        nNone/N
    });
}


bool Foam::functionObjects::coordinationNumber::write()
{
    writeMeans({"Z", "Z_wall", "pairContacts", "wallContacts", "x0"});
    return true;
}


// ************************************************************************* //
