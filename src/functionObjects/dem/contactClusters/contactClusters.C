/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "contactClusters.H"
#include "demParticles.H"
#include "addToRunTimeSelectionTable.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(contactClusters, 0);
    addToRunTimeSelectionTable(functionObject, contactClusters, dictionary);
}
}


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::functionObjects::contactClusters::writeFileHeader(Ostream& os) const
{
    writeHeader(os, "Contact clusters of module " + moduleName());
    writeHeader
    (
        os,
        "Cmax = particles in the largest cluster / all particles; clusters"
        " of >= 2 particles; means since the previous line"
    );
    writeCommented(os, "Time");
    writeTabbed(os, "Cmax");
    writeTabbed(os, "largest");
    writeTabbed(os, "clusters");
    writeTabbed(os, "meanSize");
    os  << endl;
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::contactClusters::contactClusters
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

Foam::labelList Foam::functionObjects::contactClusters::clusterSizes
(
    const label n,
    const UList<labelPair>& pairs
)
{
    labelList parent(identity(n));
    labelList size(n, 1);

    auto find = [&](label i)
    {
        while (parent[i] != i)
        {
            parent[i] = parent[parent[i]];
            i = parent[i];
        }
        return i;
    };

    for (const labelPair& p : pairs)
    {
        label a = find(p.first());
        label b = find(p.second());
        if (a != b)
        {
            if (size[a] < size[b])
            {
                std::swap(a, b);
            }
            parent[b] = a;
            size[a] += size[b];
        }
    }

    // Sizes of the roots only
    labelList sizes;
    forAll(parent, i)
    {
        if (find(i) == i)
        {
            sizes.append(size[i]);
        }
    }
    return sizes;
}


Foam::scalarList Foam::functionObjects::contactClusters::sample() const
{
    const dem::demSolver& s = module().solver();
    const label n = s.nParticles();

    DynamicList<labelPair> pairs;
    labelList wallContacts;
    s.contacts(pairs, wallContacts);

    const labelList sizes(clusterSizes(n, pairs));
    label largest = 0, nClusters = 0, inClusters = 0;
    for (const label c : sizes)
    {
        largest = max(largest, c);
        if (c >= 2)
        {
            ++nClusters;
            inClusters += c;
        }
    }

    return scalarList
    ({
        scalar(largest)/max(n, 1),
        scalar(largest),
        scalar(nClusters),
        nClusters ? scalar(inClusters)/nClusters : 0
    });
}


bool Foam::functionObjects::contactClusters::write()
{
    writeMeans({"Cmax", "largest", "clusters", "meanSize"});
    return true;
}


// ************************************************************************* //
