/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "demFunctionObject.H"
#include "demParticles.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(demFunctionObject, 0);
}
}


// * * * * * * * * * * * * * Protected Member Functions  * * * * * * * * * * //

Foam::Ostream& Foam::functionObjects::demFunctionObject::startLine()
{
    if (!headerDone_)
    {
        writeFileHeader(file());
        headerDone_ = true;
    }
    writeCurrentTime(file());
    return file();
}


void Foam::functionObjects::demFunctionObject::addSample
(
    const UList<scalar>& values
)
{
    if (sum_.size() != values.size())
    {
        sum_.setSize(values.size());
        sum_ = 0;
        nSum_ = 0;
    }
    forAll(values, i)
    {
        sum_[i] += values[i];
    }
    ++nSum_;
}


Foam::scalarList Foam::functionObjects::demFunctionObject::takeMeans()
{
    if (nSum_ == 0)
    {
        addSample(sample());
    }
    scalarList means(sum_/scalar(nSum_));
    sum_ = 0;
    nSum_ = 0;
    return means;
}


void Foam::functionObjects::demFunctionObject::writeMeans
(
    const wordList& names
)
{
    const scalarList means(takeMeans());
    Ostream& os = startLine();
    for (const scalar m : means)
    {
        os  << tab << m;
    }
    os  << endl;

    if (log)
    {
        Info<< type() << " " << name() << " write:" << nl << "   ";
        forAll(means, i)
        {
            Info<< " " << (i < names.size() ? names[i] : word("?")) << " "
                << means[i];
        }
        Info<< nl << endl;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::functionObjects::demFunctionObject::demFunctionObject
(
    const word& name,
    const Time& runTime,
    const dictionary& dict
)
:
    moduleFunctionObject<demParticles>(name, runTime),
    writeFile(runTime, name, name, dict),
    headerDone_(false),
    sum_(),
    nSum_(0)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

bool Foam::functionObjects::demFunctionObject::read(const dictionary& dict)
{
    moduleFunctionObject<demParticles>::read(dict);
    writeFile::read(dict);
    return true;
}


bool Foam::functionObjects::demFunctionObject::execute()
{
    addSample(sample());
    return true;
}


// ************************************************************************* //
