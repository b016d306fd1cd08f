/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "demDomain.H"
#include "inputChecks.H"
#include "OStringStream.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::wordList Foam::dem::demDomain::faceNames
({
    "xMin", "xMax", "yMin", "yMax", "zMin", "zMax"
});

const Foam::wordList Foam::dem::demDomain::directionNames
({
    "x", "y", "z"
});


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::dem::demDomain::demDomain(const dictionary& dict)
:
    L_(inputChecks::get<vector>(dict, "L", "The box size (Lx Ly Lz) in m")),
    periodic_(false),
    walls_()
{
    for (direction d = 0; d < 3; ++d)
    {
        if (!(L_[d] > 0))
        {
            OStringStream os;
            os  << "Box size L = " << L_ << ": every length must be > 0";
            inputChecks::fatal(dict, "L", os.str());
        }
    }

    const wordList periodicNames
    (
        dict.getOrDefault<wordList>("periodic", wordList())
    );
    for (const word& p : periodicNames)
    {
        const label d = directionNames.find(p);
        if (d < 0)
        {
            inputChecks::fatal
            (
                dict, "periodic",
                "Unknown direction '" + p + "' in 'periodic': use x, y, z"
            );
        }
        periodic_[d] = true;
    }

    const dictionary& wallsDict = dict.subOrEmptyDict("walls");
    FixedList<label, 6> faceWall(-1);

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

        wall w;
        w.name = e.keyword();
        w.face = faceNames.find
        (
            inputChecks::getChoice(wd, "face", faceNames)
        );
        w.U = wd.getOrDefault<vector>("U", Zero);
        w.contact = wd.subOrEmptyDict("contact");

        const label d = w.axis();
        if (periodic_[d])
        {
            inputChecks::fatal
            (
                wd, "face",
                "Wall " + w.name + " is on face " + faceNames[w.face]
              + " but direction " + directionNames[d] + " is periodic"
            );
        }
        if (faceWall[w.face] >= 0)
        {
            inputChecks::fatal
            (
                wd, "face",
                "Walls " + walls_[faceWall[w.face]].name + " and " + w.name
              + " are both on face " + faceNames[w.face]
            );
        }
        if (mag(w.U[d]) > 0)
        {
            inputChecks::fatal
            (
                wd, "U",
                "Wall " + w.name + " moves normal to its face (U_"
              + directionNames[d] + " != 0): plates move tangentially only"
            );
        }
        faceWall[w.face] = walls_.size();
        walls_.append(w);
    }

    for (label face = 0; face < 6; ++face)
    {
        if (!periodic_[face/2] && faceWall[face] < 0)
        {
            inputChecks::fatal
            (
                dict, "walls",
                "Face " + faceNames[face] + " is neither periodic nor a"
                " wall.\n    List direction " + directionNames[face/2]
              + " in 'periodic', or add a wall with 'face "
              + faceNames[face] + ";' to 'walls'"
            );
        }
    }
}


Foam::dem::demDomain::demDomain
(
    const vector& L,
    const FixedList<bool, 3>& periodic,
    const List<wall>& walls
)
:
    L_(L),
    periodic_(periodic),
    walls_(walls)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::vector Foam::dem::demDomain::periodicInvL() const
{
    vector inv(Zero);
    for (direction d = 0; d < 3; ++d)
    {
        if (periodic_[d])
        {
            inv[d] = 1/L_[d];
        }
    }
    return inv;
}


Foam::label Foam::dem::demDomain::findWall(const word& name) const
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


Foam::scalar Foam::dem::demDomain::wallPosition(const label wallI) const
{
    const wall& w = walls_[wallI];
    return (w.face % 2) ? L_[w.axis()] : 0;
}


Foam::scalar Foam::dem::demDomain::wallArea(const label wallI) const
{
    const label d = walls_[wallI].axis();
    return L_[(d + 1) % 3]*L_[(d + 2) % 3];
}


Foam::scalar Foam::dem::demDomain::wallGap() const
{
    return walls_.empty() ? -1 : L_[walls_[0].axis()];
}


void Foam::dem::demDomain::print(Ostream& os) const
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
    os  << ")" << nl;
    for (const wall& w : walls_)
    {
        os  << "    wall " << w.name << " on " << faceNames[w.face]
            << ", U = " << w.U << " m/s";
        if (!w.contact.empty())
        {
            os  << ", own contact parameters " << w.contact.toc();
        }
        os  << nl;
    }
}


// ************************************************************************* //
