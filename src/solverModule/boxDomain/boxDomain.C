/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "boxDomain.H"
#include "inputChecks.H"
#include "IOdictionary.H"
#include "Time.H"
#include "OStringStream.H"
#include "DynamicList.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::wordList Foam::boxDomain::faceNames
({
    "xMin", "xMax", "yMin", "yMax", "zMin", "zMax"
});

const Foam::wordList Foam::boxDomain::directionNames
({
    "x", "y", "z"
});

const Foam::word Foam::boxDomain::dictName("boxProperties");

const Foam::wordList Foam::boxDomain::boxKeys
({
    "L", "periodic", "walls"
});


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::boxDomain::setFaces(const dictionary* dictPtr)
{
    // An error at the entry of the input if there is one
    auto fail = [&](const dictionary* d, const word& key, const std::string& msg)
    {
        if (d)
        {
            inputChecks::fatal(*d, key, msg);
        }
        FatalErrorInFunction << msg.c_str() << exit(FatalError);
    };
    const dictionary* wallsDict =
        dictPtr && dictPtr->isDict("walls") ? &dictPtr->subDict("walls") : nullptr;

    for (direction d = 0; d < 3; ++d)
    {
        if (!(L_[d] > 0))
        {
            OStringStream os;
            os  << "Box size L = " << L_ << ": every length must be > 0";
            fail(dictPtr, "L", os.str());
        }
    }

    faceWall_ = -1;
    forAll(walls_, wi)
    {
        const wall& w = walls_[wi];
        const label d = w.axis();
        const dictionary* wd =
            wallsDict && wallsDict->isDict(w.name)
          ? &wallsDict->subDict(w.name) : nullptr;

        if (periodic_[d])
        {
            fail
            (
                wd, "face",
                "Wall " + w.name + " is on face " + faceNames[w.face]
              + " but direction " + directionNames[d] + " is periodic"
            );
        }
        if (faceWall_[w.face] >= 0)
        {
            fail
            (
                wd, "face",
                "Walls " + walls_[faceWall_[w.face]].name + " and " + w.name
              + " are both on face " + faceNames[w.face]
            );
        }
        if (mag(w.U[d]) > SMALL*(1 + mag(w.U)))
        {
            fail
            (
                wd, "U",
                "Wall " + w.name + " moves normal to its face (U_"
              + directionNames[d] + " != 0): walls move tangentially only"
                " (the moving-wall bounce-back and the plates of the"
                " particles are for tangential motion)"
            );
        }
        faceWall_[w.face] = wi;
    }

    for (label face = 0; face < 6; ++face)
    {
        if (!periodic_[face/2] && faceWall_[face] < 0)
        {
            fail
            (
                dictPtr, "walls",
                "Face " + faceNames[face] + " is neither periodic nor a"
                " wall.\n    List direction " + directionNames[face/2]
              + " in 'periodic', or add a wall with 'face "
              + faceNames[face] + ";' to 'walls'"
            );
        }
    }

    image_.L = L_;
    image_.invL = Zero;
    for (direction d = 0; d < 3; ++d)
    {
        if (periodic_[d])
        {
            image_.invL[d] = 1/L_[d];
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::boxDomain::boxDomain(const dictionary& dict)
:
    dict_(dict),
    L_(inputChecks::get<vector>(dict, "L", "The box size (Lx Ly Lz) in m")),
    periodic_(false),
    walls_(),
    faceWall_(-1),
    image_{Zero, Zero}
{
    const wordList periodicNames
    (
        inputChecks::getListOrDefault<wordList>(dict, "periodic", wordList())
    );
    for (const word& p : periodicNames)
    {
        const label d = directionNames.find(p);
        if (d < 0)
        {
            inputChecks::fatal
            (
                dict, "periodic",
                "Unknown direction '" + p + "' in 'periodic': allowed"
                " x, y, z"
            );
        }
        periodic_[d] = true;
    }

    const dictionary& wallsDict = dict.subOrEmptyDict("walls");
    DynamicList<wall> walls;
    for (const entry& e : wallsDict)
    {
        if (!e.isDict())
        {
            inputChecks::fatal
            (
                wallsDict, e.keyword(),
                "Wall entry '" + e.keyword() + "' is not a dictionary:"
                " name { face zMin; U (0 0 0); }"
            );
        }
        const dictionary& wd = e.dict();
        walls.append
        (
            wall
            {
                e.keyword(),
                faceNames.find(inputChecks::getChoice(wd, "face", faceNames)),
                wd.getOrDefault<vector>("U", Zero)
            }
        );
    }
    walls_.transfer(walls);

    setFaces(&dict);
}


Foam::boxDomain::boxDomain
(
    const vector& L,
    const FixedList<bool, 3>& periodic,
    const List<wall>& walls
)
:
    dict_(),
    L_(L),
    periodic_(periodic),
    walls_(walls),
    faceWall_(-1),
    image_{Zero, Zero}
{
    setFaces(nullptr);
}


Foam::boxDomain Foam::boxDomain::read
(
    const Time& runTime,
    const dictionary* moduleDict
)
{
    if (moduleDict)
    {
        for (const word& key : boxKeys)
        {
            if (moduleDict->found(key, keyType::LITERAL))
            {
                inputChecks::fatal
                (
                    *moduleDict, key,
                    "The box (L, periodic, walls) is written once per case,"
                    " in constant/" + dictName + ", which every module"
                    " reads.\n    Move '" + key + "' there and remove it"
                    " from this file (a wall's contact parameters go to"
                    " 'wallContact { <wall> { ... } }' of"
                    " particlesProperties)"
                );
            }
        }
    }

    IOobject io
    (
        dictName,
        runTime.constant(),
        runTime,
        IOobject::MUST_READ,
        IOobject::NO_WRITE,
        false           // read by each module, registered by none
    );
    if (!io.typeHeaderOk<IOdictionary>(false))
    {
        FatalErrorInFunction
            << "The case has no box: " << io.objectPath() << " is missing"
            << " or not a dictionary." << nl
            << "    Write the box there, e.g." << nl
            << "        L           (5.68e-4 5.68e-4 5.68e-4);" << nl
            << "        periodic    (x y);" << nl
            << "        walls" << nl
            << "        {" << nl
            << "            bottom  { face zMin; U (-0.3 0 0); }" << nl
            << "            top     { face zMax; U (0.3 0 0); }" << nl
            << "        }" << nl
            << exit(FatalError);
    }
    return boxDomain(IOdictionary(io));
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::boxDomain::findWall(const word& name) const
{
    forAll(walls_, wi)
    {
        if (walls_[wi].name == name)
        {
            return wi;
        }
    }
    return -1;
}


Foam::scalar Foam::boxDomain::wallPosition(const label wallI) const
{
    const wall& w = walls_[wallI];
    return (w.face % 2) ? L_[w.axis()] : 0;
}


Foam::scalar Foam::boxDomain::wallArea(const label wallI) const
{
    const label d = walls_[wallI].axis();
    return L_[(d + 1) % 3]*L_[(d + 2) % 3];
}


Foam::label Foam::boxDomain::gapDirection() const
{
    for (label d = 0; d < 3; ++d)
    {
        if (faceWall_[2*d] >= 0 && faceWall_[2*d + 1] >= 0)
        {
            return d;
        }
    }
    return -1;
}


Foam::scalar Foam::boxDomain::maxWallSpeed() const
{
    scalar U = 0;
    for (const wall& w : walls_)
    {
        U = max(U, mag(w.U));
    }
    return U;
}


void Foam::boxDomain::wrap(vector& x) const
{
    for (direction d = 0; d < 3; ++d)
    {
        if (periodic_[d])
        {
            x[d] -= L_[d]*std::floor(x[d]/L_[d]);
            if (x[d] >= L_[d])
            {
                x[d] = 0;       // (round-off of a value just below 0)
            }
        }
    }
}


void Foam::boxDomain::print(Ostream& os) const
{
    os  << "    box L = " << L_ << " m, periodic (";
    bool first = true;
    for (direction d = 0; d < 3; ++d)
    {
        if (periodic_[d])
        {
            os  << (first ? "" : " ") << directionNames[d];
            first = false;
        }
    }
    os  << ")";
    if (dict_.name().size())
    {
        os  << " from " << dict_.name();
    }
    os  << nl;
    for (const wall& w : walls_)
    {
        os  << "    wall " << w.name << " on " << faceNames[w.face]
            << ", U = " << w.U << " m/s" << nl;
    }
}


// ************************************************************************* //
