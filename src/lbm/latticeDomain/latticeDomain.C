/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "latticeDomain.H"
#include "inputChecks.H"
#include "OStringStream.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::wordList Foam::lbm::latticeDomain::faceNames
({
    "xMin", "xMax", "yMin", "yMax", "zMin", "zMax"
});

const Foam::wordList Foam::lbm::latticeDomain::directionNames
({
    "x", "y", "z"
});


// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

void Foam::lbm::latticeDomain::setFaces(const dictionary* dictPtr)
{
    faceWall_ = -1;

    forAll(walls_, wi)
    {
        const label face = walls_[wi].face;
        const label dir = face/2;

        auto fail = [&](const std::string& msg)
        {
            if (dictPtr && dictPtr->isDict("walls"))
            {
                inputChecks::fatal
                (
                    dictPtr->subDict("walls"), walls_[wi].name, msg
                );
            }
            FatalErrorInFunction << msg.c_str() << exit(FatalError);
        };

        if (periodic_[dir])
        {
            fail
            (
                "Wall " + walls_[wi].name + " is on face " + faceNames[face]
              + " but direction " + directionNames[dir] + " is periodic"
            );
        }
        if (faceWall_[face] >= 0)
        {
            fail
            (
                "Walls " + walls_[faceWall_[face]].name + " and "
              + walls_[wi].name + " are both on face " + faceNames[face]
            );
        }
        if (mag(walls_[wi].U[dir]) > SMALL*(1 + mag(walls_[wi].U)))
        {
            fail
            (
                "Wall " + walls_[wi].name + " moves normal to its face"
                " (U_" + directionNames[dir] + " != 0): the moving-wall"
                " bounce-back is for tangential motion only"
            );
        }
        faceWall_[face] = wi;
    }

    for (label face = 0; face < 6; ++face)
    {
        if (!periodic_[face/2] && faceWall_[face] < 0)
        {
            OStringStream os;
            os  << "Face " << faceNames[face] << " is neither periodic nor"
                << " a wall." << nl
                << "    List direction " << directionNames[face/2]
                << " in 'periodic', or add a wall with 'face "
                << faceNames[face] << ";' to 'walls'";
            if (dictPtr)
            {
                inputChecks::fatal(*dictPtr, "walls", os.str());
            }
            FatalErrorInFunction << os.str().c_str() << exit(FatalError);
        }
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::lbm::latticeDomain::latticeDomain
(
    const dictionary& dict,
    const scalar dx
)
:
    n_(Zero),
    periodic_(false),
    walls_(),
    faceWall_(-1)
{
    const vector L
    (
        inputChecks::get<vector>(dict, "L", "The box size (Lx Ly Lz) in m")
    );

    for (direction d = 0; d < 3; ++d)
    {
        const scalar cells = L[d]/dx;
        const label nd = label(cells + 0.5);
        if (nd < 1 || mag(cells - nd) > 1e-6*cells)
        {
            OStringStream os;
            os  << "L_" << directionNames[d] << " = " << L[d]
                << " m is not a whole number of cells of dx = " << dx
                << " m (L/dx = " << cells << ")." << nl
                << "    Use L_" << directionNames[d] << " = "
                << max(label(1), nd)*dx << " m, or a dx that divides it";
            inputChecks::fatal(dict, "L", os.str());
        }
        n_[d] = nd;
    }

    const wordList periodicDirs
    (
        dict.getOrDefault<wordList>("periodic", wordList())
    );
    for (const word& d : periodicDirs)
    {
        const label dir = directionNames.find(d);
        if (dir < 0)
        {
            inputChecks::fatal
            (
                dict, "periodic",
                "Unknown direction '" + d + "' in 'periodic': allowed"
                " x, y, z"
            );
        }
        periodic_[dir] = true;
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
                "Wall " + e.keyword() + " must be a dictionary"
                " { face zMin; U (0 0 0); }"
            );
        }
        const dictionary& wd = e.dict();
        const word face = inputChecks::getChoice(wd, "face", faceNames);

        walls.append
        (
            wall
            {
                e.keyword(),
                faceNames.find(face),
                wd.getOrDefault<vector>("U", Zero)
            }
        );
    }
    walls_.transfer(walls);

    setFaces(&dict);
}


Foam::lbm::latticeDomain::latticeDomain
(
    const labelVector& n,
    const FixedList<bool, 3>& periodic,
    const List<wall>& walls
)
:
    n_(n),
    periodic_(periodic),
    walls_(walls),
    faceWall_(-1)
{
    setFaces(nullptr);
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::label Foam::lbm::latticeDomain::findWall(const word& name) const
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


Foam::scalar Foam::lbm::latticeDomain::maxWallSpeed() const
{
    scalar U = 0;
    for (const wall& w : walls_)
    {
        U = max(U, mag(w.U));
    }
    return U;
}


Foam::label Foam::lbm::latticeDomain::minWallGap() const
{
    label gap = 0;
    for (direction d = 0; d < 3; ++d)
    {
        if (faceWall_[2*d] >= 0 && faceWall_[2*d + 1] >= 0)
        {
            gap = (gap == 0 ? n_[d] : min(gap, n_[d]));
        }
    }
    return gap;
}


void Foam::lbm::latticeDomain::print(Ostream& os, const scalar dx) const
{
    os  << "    lattice " << n_.x() << " x " << n_.y() << " x " << n_.z()
        << " = " << nCells() << " cells, box " << dx*vector(n_) << " m"
        << nl << "    periodic:";
    for (direction d = 0; d < 3; ++d)
    {
        if (periodic_[d])
        {
            os  << ' ' << directionNames[d];
        }
    }
    os  << nl;
    for (const wall& w : walls_)
    {
        os  << "    wall " << w.name << " on " << faceNames[w.face]
            << ", U = " << w.U << " m/s" << nl;
    }
}


// ************************************************************************* //
