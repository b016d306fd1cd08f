/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "boxDecomposition.H"
#include "inputChecks.H"
#include "IOdictionary.H"
#include "Time.H"
#include "Pstream.H"

// * * * * * * * * * * * * * * Static Data Members * * * * * * * * * * * * * //

const Foam::word Foam::boxDecomposition::dictName("decomposeParDict");


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

Foam::boxDecomposition::boxDecomposition()
:
    blocks_(1, 1, 1),
    rank_(0)
{}


Foam::boxDecomposition::boxDecomposition
(
    const labelVector& blocks,
    const label rank
)
:
    blocks_(blocks),
    rank_(rank)
{}


// * * * * * * * * * * * * * * * * * Selector  * * * * * * * * * * * * * * * //

Foam::boxDecomposition Foam::boxDecomposition::read(const Time& runTime)
{
    if (!Pstream::parRun())
    {
        return boxDecomposition();
    }

    // An IOdictionary is global: the processor cases read the root
    // case's system/
    const IOdictionary dict
    (
        IOobject
        (
            dictName,
            runTime.system(),
            runTime,
            IOobject::MUST_READ,
            IOobject::NO_WRITE,
            false
        )
    );
    return boxDecomposition(blocksOf(dict, Pstream::nProcs()), Pstream::myProcNo());
}


Foam::labelVector Foam::boxDecomposition::blocksOf
(
    const dictionary& dict,
    const label nProcs
)
{
    const label nSub = inputChecks::get<label>
    (
        dict, "numberOfSubdomains", "The number of processes of the run"
    );
    if (nProcs < 0)
    {
        if (nSub < 2)
        {
            inputChecks::fatal
            (
                dict, "numberOfSubdomains",
                "numberOfSubdomains " + std::to_string(nSub) + ": a split"
                " needs 2 processes at least"
            );
        }
        return blocksOf(dict, nSub);
    }
    if (nSub != nProcs)
    {
        inputChecks::fatal
        (
            dict, "numberOfSubdomains",
            "numberOfSubdomains " + std::to_string(nSub) + " but the run has "
          + std::to_string(nProcs) + " processes: set it to "
          + std::to_string(nProcs) + " (with n of that product), or run"
            " mpirun -np " + std::to_string(nSub)
        );
    }

    const word method = inputChecks::get<word>
    (
        dict, "method", "simple or hierarchical"
    );
    if (method != "simple" && method != "hierarchical")
    {
        inputChecks::fatal
        (
            dict, "method",
            "method " + method + " is not available: the box lattice has no"
            " mesh to partition, it is split into blocks.\n    Use simple or"
            " hierarchical, with n (nx ny nz) in coeffs"
        );
    }

    const word coeffsName =
        dict.found("coeffs", keyType::LITERAL)
      ? word("coeffs")
      : method + "Coeffs";
    if (!dict.isDict(coeffsName))
    {
        inputChecks::fatal
        (
            dict, coeffsName,
            "Missing sub-dictionary coeffs (or " + method + "Coeffs) with"
            " n (nx ny nz), the blocks in each direction"
        );
    }
    const dictionary& coeffs = dict.subDict(coeffsName);
    const labelVector n = inputChecks::get<labelVector>
    (
        coeffs, "n", "The blocks in x, y and z, e.g. n (2 1 1)"
    );
    if (cmptMin(n) < 1 || n.x()*n.y()*n.z() != nProcs)
    {
        OStringStream os;
        os  << "n " << n << " gives " << n.x()*n.y()*n.z() << " blocks;"
            << " each must be at least 1 and their product the number of"
            << " processes, " << nProcs;
        inputChecks::fatal(coeffs, "n", os.str());
    }
    if (method == "hierarchical")
    {
        inputChecks::getChoice
        (
            coeffs, "order",
            {"xyz", "xzy", "yxz", "yzx", "zxy", "zyx"}, "xyz"
        );
    }

    return n;
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

Foam::labelVector Foam::boxDecomposition::blockOf(const label rank) const
{
    return labelVector
    (
        rank % blocks_.x(),
        (rank/blocks_.x()) % blocks_.y(),
        rank/(blocks_.x()*blocks_.y())
    );
}


Foam::label Foam::boxDecomposition::rankOf(const labelVector& b) const
{
    return b.x() + blocks_.x()*(b.y() + blocks_.y()*b.z());
}


Foam::label Foam::boxDecomposition::start
(
    const label n,
    const label p,
    const label i
)
{
    return i*(n/p) + min(i, n % p);
}


Foam::label Foam::boxDecomposition::part
(
    const label n,
    const label p,
    const label c
)
{
    const label q = n/p;
    const label r = n % p;
    return c < r*(q + 1) ? c/(q + 1) : r + (c - r*(q + 1))/q;
}


void Foam::boxDecomposition::cells
(
    const labelVector& n,
    labelVector& offset,
    labelVector& size,
    const label rank
) const
{
    const labelVector b(blockOf(rank));
    for (direction d = 0; d < 3; ++d)
    {
        offset[d] = start(n[d], blocks_[d], b[d]);
        size[d] = start(n[d], blocks_[d], b[d] + 1) - offset[d];
    }
}


Foam::label Foam::boxDecomposition::ownerOfCell
(
    const labelVector& n,
    const labelVector& c
) const
{
    return rankOf
    (
        labelVector
        (
            part(n.x(), blocks_.x(), c.x()),
            part(n.y(), blocks_.y(), c.y()),
            part(n.z(), blocks_.z(), c.z())
        )
    );
}


// ************************************************************************* //
