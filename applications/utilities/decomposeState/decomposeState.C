/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later (links OpenFOAM)
-------------------------------------------------------------------------------
Application
    decomposeState

Group
    grpParallelUtilities

Description
    Converts a written state between a serial and a parallel run, so that
    either kind continues the other's: one time directory of the serial
    run, <time>/, into processor<N>/<time>/ for the blocks of
    system/decomposeParDict, or with -reconstruct the processors' time
    directory back into <time>/. There is no mesh: this is not
    decomposePar, it moves the run's restart state only.

    The fluid's state (<time>/fluid/state, class lbmState) is split into
    the blocks, or joined from them, cell by cell, ghost layers included,
    so the populations are those the other kind of run would hold at that
    step: continued, the run is the one that never changed its kind
    (bitwise where the parallel run is the serial one, a split across a
    non-periodic z; doc/parallel.md). Every other file of the time
    (particles and their contacts, the coupling, uniform/) is the same on
    every process of a parallel run: it is copied, and on -reconstruct
    checked to be equal on every processor. Particles split between the
    processes (a particle module's decomposition split, with the file
    split beside its state) are joined on -reconstruct: all particles in
    id order, and the contact histories by the pairs' ids, from which the
    serial run builds its list anew (it continues the split run to
    round-off, not bitwise). A whole state decomposed is split by the
    split run when it reads it. The time's uniform/complete
    is written last, so an interrupted conversion leaves a time that
    restarts skip.

Usage
    \b decomposeState [-time <time>] [-reconstruct] [-overwrite]

    - \par -time \<time\>
      The time to convert (default: the latest complete one)

    - \par -reconstruct
      From processor<N>/<time>/ into <time>/

    - \par -overwrite
      Replace the time where it exists already (default: refused)

    Then continue with the other kind of run: mpirun -np N lbmDemFoam
    -parallel after decomposeState, lbmDemFoam after decomposeState
    -reconstruct (startFrom latestTime).

\*---------------------------------------------------------------------------*/

#include "argList.H"
#include "Time.H"
#include "IOdictionary.H"
#include "IFstream.H"
#include "OFstream.H"
#include "OSspecific.H"
#include "boxDecomposition.H"
#include "binaryState.H"
#include "kernelTypes.H"
#include "lbmStateHeader.H"
#include "demSolver.H"
#include "lbmDemCoupling.H"
#include "PtrList.H"
#include "UPtrList.H"
#include <cstring>
#include <fstream>
#include <iterator>
#include <vector>

using namespace Foam;

// * * * * * * * * * * * * * * * Local Functions * * * * * * * * * * * * * //

namespace
{

//- A fluid state: its entries (those of LbmSolver::write) and the
//  populations as raw values
struct fluidState
:
    public lbm::lbmStateHeader
{
    labelVector size;               //!< this block's cells
    std::vector<char> values;       //!< Q blocks of the padded grid

    lbm::latticeGrid grid() const
    {
        return lbm::paddedGrid(size.x(), size.y(), size.z(), valueSize());
    }
};


//- The FoamFile class of a file, or empty if it has no header
word headerClass(const fileName& path, const Time& runTime)
{
    IFstream is(path, IOstream::BINARY);
    IOobject io(path.name(), runTime.timeName(), runTime);
    if (!is.good() || !io.readHeader(is))
    {
        return word::null;
    }
    return io.headerClassName();
}


template<class Real>
void readValues(Istream& is, fluidState& s, const std::size_t n)
{
    s.values.resize(n*sizeof(Real));
    binaryState::readBlock
    (
        is, "populations", reinterpret_cast<Real*>(s.values.data()), n
    );
}


template<class Real>
void writeValues(Ostream& os, const fluidState& s)
{
    binaryState::writeBlock
    (
        os, "populations", reinterpret_cast<const Real*>(s.values.data()),
        s.values.size()/sizeof(Real)
    );
}


fluidState readFluid(const fileName& path, const Time& runTime)
{
    IFstream is(path, IOstream::BINARY);
    IOobject io(path.name(), runTime.timeName(), runTime);
    if (!is.good() || !io.readHeader(is))
    {
        FatalIOErrorInFunction(is)
            << "Cannot read the fluid state " << path << exit(FatalIOError);
    }
    fluidState s;
    s.read(is);

    // This block's cells: those of the block that starts at its offset
    const boxDecomposition dec(s.blocks, 0);
    bool found = false;
    for (label r = 0; r < dec.nBlocks() && !found; ++r)
    {
        labelVector offset;
        dec.cells(s.cells, offset, s.size, r);
        found = (offset == s.offset);
    }
    if (!found)
    {
        FatalIOErrorInFunction(is)
            << "No block of the split " << s.blocks << " of " << s.cells
            << " cells starts at " << s.offset << " (" << path << ")"
            << exit(FatalIOError);
    }
    const std::size_t n = std::size_t(s.Q())*s.grid().blockSize;
    if (s.precision == "single")
    {
        readValues<float>(is, s, n);
    }
    else
    {
        readValues<double>(is, s, n);
    }
    return s;
}


void writeFluid
(
    const fileName& path,
    const fluidState& s,
    const Time& runTime,
    const word& timeName
)
{
    mkDir(path.path());
    OFstream os(path, IOstream::BINARY);
    IOobject io(path.name(), timeName, path.path().name(), runTime);
    io.writeHeader(os, lbm::lbmStateHeader::fileClass());
    s.write(os);
    if (s.precision == "single")
    {
        writeValues<float>(os, s);
    }
    else
    {
        writeValues<double>(os, s);
    }
    if (!os.good())
    {
        FatalErrorInFunction << "Cannot write " << path << exit(FatalError);
    }
}


//- Copy the cells (ghost layers included) of block b of the serial state
//  between the two: into the block (toBlock), or from it into the cells
//  the block owns, and the serial ghosts beyond its outer faces
void mapBlock(fluidState& serial, fluidState& b, const bool toBlock)
{
    const lbm::latticeGrid gs(serial.grid());
    const lbm::latticeGrid gb(b.grid());
    const std::size_t v = serial.valueSize();
    const label Q = serial.Q();
    const labelVector& n = serial.cells;

    for (int z = -1; z <= b.size.z(); ++z)
    {
        for (int y = -1; y <= b.size.y(); ++y)
        {
            for (int x = -1; x <= b.size.x(); ++x)
            {
                const int g[3] =
                    {x + b.offset.x(), y + b.offset.y(), z + b.offset.z()};
                if (!toBlock)
                {
                    // A ghost of the block is the serial run's cell only
                    // at an outer face of the lattice
                    const int l[3] = {x, y, z};
                    bool owned = true;
                    for (int d = 0; d < 3; ++d)
                    {
                        const bool ghost = l[d] < 0 || l[d] >= b.size[d];
                        const bool outer = g[d] < 0 || g[d] >= n[d];
                        owned = owned && (!ghost || outer);
                    }
                    if (!owned)
                    {
                        continue;
                    }
                }
                const std::ptrdiff_t is = gs.index(g[0], g[1], g[2]);
                const std::ptrdiff_t ib = gb.index(x, y, z);
                for (label q = 0; q < Q; ++q)
                {
                    char* s = serial.values.data() + v*(q*gs.blockSize + is);
                    char* d = b.values.data() + v*(q*gb.blockSize + ib);
                    if (toBlock)
                    {
                        std::memcpy(d, s, v);
                    }
                    else
                    {
                        std::memcpy(s, d, v);
                    }
                }
            }
        }
    }
}


//- The files under a directory, relative to it, sorted
fileNameList filesUnder(const fileName& dir, const fileName& rel = fileName())
{
    DynamicList<fileName> files;
    const fileName here(rel.empty() ? dir : dir/rel);
    for (const fileName& f : readDir(here, fileName::FILE, false))
    {
        files.append(rel.empty() ? f : rel/f);
    }
    for (const fileName& d : readDir(here, fileName::DIRECTORY, false))
    {
        files.append(filesUnder(dir, rel.empty() ? d : rel/d));
    }
    Foam::sort(files);
    return fileNameList(files);
}


bool sameBytes(const fileName& a, const fileName& b)
{
    std::ifstream fa(a, std::ios::binary), fb(b, std::ios::binary);
    const std::vector<char> ca
    (
        (std::istreambuf_iterator<char>(fa)), std::istreambuf_iterator<char>()
    );
    const std::vector<char> cb
    (
        (std::istreambuf_iterator<char>(fb)), std::istreambuf_iterator<char>()
    );
    return ca == cb;
}


//- The latest time of dir with uniform/complete
word latestComplete(const fileName& dir, const Time& runTime)
{
    const instantList times(TimePaths::findTimes(dir, runTime.constant()));
    for (label i = times.size() - 1; i >= 0; --i)
    {
        if (isFile(dir/times[i].name()/"uniform"/"complete"))
        {
            return times[i].name();
        }
    }
    return word::null;
}


//- The time directory name of t in dir (its written spelling)
word timeIn(const fileName& dir, const scalar t, const Time& runTime)
{
    for (const instant& i : TimePaths::findTimes(dir, runTime.constant()))
    {
        if (mag(i.value() - t) <= 1e-9*mag(t) + VSMALL)
        {
            return i.name();
        }
    }
    return word::null;
}

} // End anonymous namespace


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Converts a written state between a serial and a parallel run"
        " (the fluid's populations split into or joined from the blocks of"
        " system/decomposeParDict; the other files copied)"
    );
    argList::noParallel();
    argList::noFunctionObjects();
    argList::addOption("time", "time", "The time to convert (default: the latest complete one)");
    argList::addBoolOption("reconstruct", "From processor*/<time>/ into <time>/");
    argList::addBoolOption("overwrite", "Replace the time where it exists");

    #include "setRootCase.H"
    #include "createTime.H"

    const bool reconstruct = args.found("reconstruct");
    const fileName root(runTime.path());

    // The processors: from system/decomposeParDict, or the directories
    labelVector blocks(1, 1, 1);
    label nProcs = 0;
    if (reconstruct)
    {
        while (isDir(root/("processor" + Foam::name(nProcs))))
        {
            ++nProcs;
        }
        if (nProcs < 2)
        {
            FatalErrorInFunction
                << "No processor* directories in " << root << " (a parallel"
                << " run writes them): nothing to reconstruct"
                << exit(FatalError);
        }
    }
    else
    {
        const IOdictionary decomposeDict
        (
            IOobject
            (
                boxDecomposition::dictName, runTime.system(), runTime,
                IOobject::MUST_READ, IOobject::NO_WRITE, false
            )
        );
        blocks = boxDecomposition::blocksOf(decomposeDict, -1);
        nProcs = blocks.x()*blocks.y()*blocks.z();
    }
    auto procDir = [&](const label r)
    {
        return root/("processor" + Foam::name(r));
    };

    // The time: given, or the latest complete one of the source
    const fileName source0(reconstruct ? procDir(0) : root);
    word timeName;
    if (args.found("time"))
    {
        timeName = timeIn(source0, args.get<scalar>("time"), runTime);
        if (timeName.empty())
        {
            FatalErrorInFunction
                << "No time " << args["time"] << " in " << source0
                << exit(FatalError);
        }
    }
    else
    {
        timeName = latestComplete(source0, runTime);
        if (timeName.empty())
        {
            FatalErrorInFunction
                << "No complete time directory (with uniform/complete) in "
                << source0 << ": no run's state to convert" << exit(FatalError);
        }
    }
    for (label r = 0; r < (reconstruct ? nProcs : 1); ++r)
    {
        const fileName src((reconstruct ? procDir(r) : root)/timeName);
        if (!isFile(src/"uniform"/"complete"))
        {
            FatalErrorInFunction
                << src << " is not a complete state (no uniform/complete: the"
                << " start time's inputs, or a run stopped while writing)"
                << exit(FatalError);
        }
    }

    // The destination must not hold the time, unless -overwrite
    DynamicList<fileName> dests;
    if (reconstruct)
    {
        dests.append(root/timeName);
    }
    else
    {
        for (label r = 0; r < nProcs; ++r)
        {
            dests.append(procDir(r)/timeName);
        }
    }
    for (const fileName& d : dests)
    {
        if (isDir(d))
        {
            if (!args.found("overwrite"))
            {
                FatalErrorInFunction
                    << d << " exists already. Remove it, or convert with"
                    << " -overwrite" << exit(FatalError);
            }
            rmDir(d);
        }
    }

    const fileName src0(source0/timeName);
    const fileNameList files(filesUnder(src0));
    Info<< (reconstruct ? "Reconstructing " : "Decomposing ") << "time "
        << timeName << " ("
        << files.size() << " files) " << (reconstruct ? "from " : "into ")
        << nProcs << " processors" << nl;

    // Particles split between the processes (decomposition split): each
    // processor holds its own, joined here into one whole state
    DynamicList<fileName> joined;
    if (reconstruct)
    {
        for (const fileName& f : files)
        {
            if (f.name() != "split")
            {
                continue;
            }
            const fileName m(f.path());
            PtrList<IFstream> states(nProcs), splits(nProcs), contacts(nProcs);
            auto open = [&](PtrList<IFstream>& l, const word& file)
            {
                forAll(l, r)
                {
                    const fileName path(procDir(r)/timeName/m/file);
                    l.set(r, new IFstream(path, IOstream::BINARY));
                    IOobject io(file, timeName, m, runTime);
                    if (!l[r].good() || !io.readHeader(l[r]))
                    {
                        FatalErrorInFunction
                            << "Cannot read " << path << exit(FatalError);
                    }
                }
            };
            open(states, "state");
            open(splits, "split");
            open(contacts, "contacts");
            UPtrList<Istream> st(nProcs), sp(nProcs), ct(nProcs);
            forAll(st, r)
            {
                st.set(r, &states[r]);
                sp.set(r, &splits[r]);
                ct.set(r, &contacts[r]);
            }
            mkDir(root/timeName/m);
            OFstream os(root/timeName/m/"state", IOstream::BINARY);
            IOobject(word("state"), timeName, m, runTime)
                .writeHeader(os, word("demParticleState"));
            OFstream cs(root/timeName/m/"contacts", IOstream::BINARY);
            IOobject(word("contacts"), timeName, m, runTime)
                .writeHeader(cs, word("demContacts"));
            dem::demSolver::joinStates(st, sp, ct, os, cs);
            if (!os.good() || !cs.good())
            {
                FatalErrorInFunction
                    << "Cannot write " << root/timeName/m << exit(FatalError);
            }
            Info<< "    " << m << ": the processors' particles joined" << nl;
            joined.append(m/"state");
            joined.append(m/"split");
            joined.append(m/"contacts");
        }
    }

    label nFluid = 0;
    for (const fileName& f : files)
    {
        if (f == "uniform/complete" || joined.found(f))
        {
            continue;
        }
        if (headerClass(src0/f, runTime) == lbm::lbmStateHeader::fileClass())
        {
            ++nFluid;
            if (reconstruct)
            {
                List<fluidState> parts(nProcs);
                forAll(parts, r)
                {
                    parts[r] = readFluid(procDir(r)/timeName/f, runTime);
                }
                fluidState serial(parts[0]);
                const boxDecomposition dec(serial.blocks, 0);
                if (dec.nBlocks() != nProcs)
                {
                    FatalErrorInFunction
                        << procDir(0)/timeName/f << " is a block of a split "
                        << serial.blocks << " (" << dec.nBlocks()
                        << " processors), but the case has " << nProcs
                        << " processor directories" << exit(FatalError);
                }
                serial.blocks = labelVector(1, 1, 1);
                serial.offset = Zero;
                serial.size = serial.cells;
                serial.values.assign
                (
                    serial.valueSize()*serial.Q()*serial.grid().blockSize, 0
                );
                forAll(parts, r)
                {
                    labelVector offset, size;
                    dec.cells(serial.cells, offset, size, r);
                    if
                    (
                        parts[r].offset != offset || parts[r].size != size
                     || parts[r].blocks != dec.blocks()
                     || parts[r].nSteps != serial.nSteps
                     || parts[r].lattice != serial.lattice
                     || parts[r].precision != serial.precision
                    )
                    {
                        FatalErrorInFunction
                            << procDir(r)/timeName/f << " is block "
                            << parts[r].offset << " of " << parts[r].blocks
                            << " at step " << parts[r].nSteps << "; expected"
                            << " block " << offset << " of " << dec.blocks()
                            << " at step " << serial.nSteps
                            << exit(FatalError);
                    }
                    mapBlock(serial, parts[r], false);
                }
                writeFluid(root/timeName/f, serial, runTime, timeName);
            }
            else
            {
                fluidState serial(readFluid(src0/f, runTime));
                if (serial.blocks != labelVector(1, 1, 1))
                {
                    FatalErrorInFunction
                        << src0/f << " is a block of a parallel run's state"
                        << exit(FatalError);
                }
                const boxDecomposition dec(blocks, 0);
                for (label r = 0; r < nProcs; ++r)
                {
                    fluidState b(serial);
                    b.blocks = blocks;
                    dec.cells(serial.cells, b.offset, b.size, r);
                    if (cmptMin(b.size) < 1)
                    {
                        FatalErrorInFunction
                            << "The split " << blocks << " leaves processor "
                            << r << " no cells of the " << serial.cells
                            << " lattice" << exit(FatalError);
                    }
                    b.values.assign
                    (
                        b.valueSize()*b.Q()*b.grid().blockSize, 0
                    );
                    mapBlock(serial, b, true);
                    writeFluid(procDir(r)/timeName/f, b, runTime, timeName);
                }
            }
        }
        else if
        (
            reconstruct
         && headerClass(src0/f, runTime) == "couplingState"
         && !sameBytes(procDir(0)/timeName/f, procDir(1)/timeName/f)
        )
        {
            // A coupling of particles split between the processes: each
            // holds its own particles' slaved fluid, joined here
            PtrList<IFstream> states(nProcs);
            UPtrList<Istream> st(nProcs);
            forAll(states, r)
            {
                const fileName path(procDir(r)/timeName/f);
                states.set(r, new IFstream(path, IOstream::BINARY));
                IOobject io(f.name(), timeName, f.path(), runTime);
                if (!states[r].good() || !io.readHeader(states[r]))
                {
                    FatalErrorInFunction
                        << "Cannot read " << path << exit(FatalError);
                }
                st.set(r, &states[r]);
            }
            mkDir((root/timeName/f).path());
            OFstream os(root/timeName/f, IOstream::BINARY);
            IOobject(f.name(), timeName, f.path(), runTime)
                .writeHeader(os, word("couplingState"));
            lbmDemCoupling::joinStates(st, os);
            if (!os.good())
            {
                FatalErrorInFunction
                    << "Cannot write " << root/timeName/f << exit(FatalError);
            }
            Info<< "    " << f.path() << ": the processors' coupling joined"
                << nl;
        }
        else if (reconstruct)
        {
            for (label r = 1; r < nProcs; ++r)
            {
                if (!sameBytes(procDir(0)/timeName/f, procDir(r)/timeName/f))
                {
                    FatalErrorInFunction
                        << procDir(r)/timeName/f << " differs from "
                        << procDir(0)/timeName/f << ": only the fluid's"
                        << " state is split, every other file of a parallel"
                        << " run's time is the same on every processor"
                        << exit(FatalError);
                }
            }
            mkDir((root/timeName/f).path());
            cp(src0/f, root/timeName/f);
        }
        else
        {
            for (label r = 0; r < nProcs; ++r)
            {
                mkDir((procDir(r)/timeName/f).path());
                cp(src0/f, procDir(r)/timeName/f);
            }
        }
    }
    if (!nFluid)
    {
        Info<< "    (no fluid state: the other files copied)" << nl;
    }
    for (const fileName& d : dests)
    {
        cp(src0/"uniform"/"complete", d/"uniform"/"complete");
    }

    const std::string wrote
    (
        reconstruct
      ? std::string(root/timeName)
      : "processor0 ... processor" + std::to_string(nProcs - 1) + " of "
        + std::string(root) + ", time " + timeName
    );
    const std::string next
    (
        reconstruct
      ? std::string("lbmDemFoam")
      : "mpirun -np " + std::to_string(nProcs) + " lbmDemFoam -parallel"
    );
    Info<< "Wrote " << wrote.c_str() << nl
        << "Continue with " << next.c_str() << " (startFrom latestTime)" << nl
        << "End" << nl;
    return 0;
}


// ************************************************************************* //
