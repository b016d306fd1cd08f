/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
\*---------------------------------------------------------------------------*/

#include "LbmSolver.H"
#include "error.H"
#include "binaryState.H"
#include "lbmStateHeader.H"
#include "Pstream.H"
#include "PstreamBuffers.H"
#include <cmath>
#include <type_traits>
#include <algorithm>
#include <chrono>

// * * * * * * * * * * * * * Private Member Functions  * * * * * * * * * * * //

template<class L, class Real>
void Foam::lbm::LbmSolver<L, Real>::setGrid()
{
    const labelVector& n = domain_.localN();
    grid_ = paddedGrid(n.x(), n.y(), n.z(), sizeof(Real));
}


template<class L, class Real>
bool Foam::lbm::LbmSolver<L, Real>::inBox(const int c[3]) const
{
    const labelVector& n = domain_.localN();
    return
        c[0] >= 0 && c[0] < n.x()
     && c[1] >= 0 && c[1] < n.y()
     && c[2] >= 0 && c[2] < n.z();
}


template<class L, class Real>
Foam::label Foam::lbm::LbmSolver<L, Real>::ghostImage
(
    const int g[3],
    int img[3]
) const
{
    const labelVector& n = domain_.n();
    const labelVector& o = domain_.offset();
    const FixedList<bool, 3>& periodic = domain_.periodic();

    label face = -1;
    for (int d = 0; d < 3; ++d)
    {
        img[d] = g[d] + o[d];
        if (img[d] >= 0 && img[d] < n[d])
        {
            continue;
        }
        if (periodic[d])
        {
            img[d] = (img[d] + n[d]) % n[d];
        }
        else if (face < 0)
        {
            face = 2*d + (g[d] < 0 ? 0 : 1);
        }
    }
    return face;
}


template<class L, class Real>
typename Foam::lbm::LbmSolver<L, Real>::wallRun
Foam::lbm::LbmSolver<L, Real>::wallLink
(
    const int i,
    const int xi[3],
    const std::ptrdiff_t ghost,
    const label wi
) const
{
    const std::ptrdiff_t bs = grid_.blockSize;
    const vector& uw = wallU_[wi];
    const scalar cu =
        L::c[i][0]*uw.x()
      + L::c[i][1]*uw.y()
      + L::c[i][2]*uw.z();

    return wallRun
    {
        i*bs + grid_.index(xi[0], xi[1], xi[2]),
        opposite(i)*bs + ghost,
        1,
        Real(6*L::w[i]*cu),
        i
    };
}


template<class L, class Real>
void Foam::lbm::LbmSolver<L, Real>::addGhostLinks
(
    const int g[3],
    std::vector<periodicLink>& periodicLinks,
    List<std::vector<wallRun>>& wallLinks,
    List<std::vector<haloLink>>& haloLinks
) const
{
    int img[3];
    const label face = ghostImage(g, img);
    const std::ptrdiff_t bs = grid_.blockSize;
    const std::ptrdiff_t gIdx = grid_.index(g[0], g[1], g[2]);

    const labelVector& o = domain_.offset();
    const label owner =
        face < 0
      ? domain_.decomposition().ownerOfCell
        (
            domain_.n(), labelVector(img[0], img[1], img[2])
        )
      : -1;

    for (int i = 1; i < L::Q; ++i)
    {
        const int xi[3] =
        {
            g[0] + L::c[i][0], g[1] + L::c[i][1], g[2] + L::c[i][2]
        };
        if (!inBox(xi))
        {
            continue;
        }

        const int io = opposite(i);
        if (face < 0 && owner == domain_.decomposition().rank())
        {
            periodicLinks.push_back
            ({
                io*bs + gIdx,
                io*bs + grid_.index(img[0] - o[0], img[1] - o[1], img[2] - o[2])
            });
        }
        else if (face < 0)
        {
            haloLinks[owner].push_back
            (
                {io*bs + gIdx, {img[0], img[1], img[2], io}}
            );
        }
        else
        {
            const label wi = domain_.faceWall(face);
            wallLinks[wi].push_back(wallLink(i, xi, gIdx, wi));
        }
    }
}


template<class L, class Real>
std::vector<typename Foam::lbm::LbmSolver<L, Real>::periodicRun>
Foam::lbm::LbmSolver<L, Real>::mergePeriodicLinks
(
    std::vector<periodicLink> links
)
{
    // Runs of equally spaced addresses with one shift from image to ghost
    // (rows of a ghost plane, and the ghost columns of a periodic x, one
    // row apart): the passes then stream through memory. Grouped by the
    // shift, in address order within a group
    std::sort
    (
        links.begin(),
        links.end(),
        [](const periodicLink& a, const periodicLink& b)
        {
            const std::ptrdiff_t sa = a.first - a.second;
            const std::ptrdiff_t sb = b.first - b.second;
            return sa < sb || (sa == sb && a.first < b.first);
        }
    );

    std::vector<periodicRun> runs;
    for (const periodicLink& lk : links)
    {
        if (runs.size())
        {
            // A second link sets the spacing of a run, later ones keep it
            periodicRun& r = runs.back();
            const std::ptrdiff_t step = lk.first - r.ghost;
            const bool sameShift =
                (lk.first - lk.second == r.ghost - r.image);
            if (sameShift && (r.length == 1 || step == r.length*r.stride))
            {
                if (r.length == 1)
                {
                    r.stride = step;
                }
                ++r.length;
                continue;
            }
        }
        runs.push_back({lk.first, lk.second, 1, 1});
    }
    return runs;
}


template<class L, class Real>
std::vector<typename Foam::lbm::LbmSolver<L, Real>::wallRun>
Foam::lbm::LbmSolver<L, Real>::mergeWallLinks(std::vector<wallRun> links)
{
    // In address order, links of one direction and term into consecutive
    // cells from consecutive ghosts (a ghost row) become one run
    std::sort
    (
        links.begin(), links.end(),
        [](const wallRun& a, const wallRun& b) { return a.in < b.in; }
    );

    std::vector<wallRun> runs;
    for (const wallRun& lk : links)
    {
        if
        (
            runs.size()
         && lk.dir == runs.back().dir
         && lk.term == runs.back().term
         && lk.in == runs.back().in + runs.back().length
         && lk.ghost == runs.back().ghost + runs.back().length
        )
        {
            ++runs.back().length;
        }
        else
        {
            runs.push_back(lk);
        }
    }
    return runs;
}


template<class L, class Real>
void Foam::lbm::LbmSolver<L, Real>::setLinks()
{
    const labelVector& n = domain_.localN();

    // Single links of every ghost cell first, merged into runs below
    std::vector<periodicLink> periodicLinks;
    List<std::vector<wallRun>> wallLinks(domain_.walls().size());
    const label nProcs = domain_.decomposition().nBlocks();
    List<std::vector<haloLink>> haloLinks(nProcs);

    for (int z = -1; z <= n.z(); ++z)
    {
        for (int y = -1; y <= n.y(); ++y)
        {
            for (int x = -1; x <= n.x(); ++x)
            {
                const int g[3] = {x, y, z};
                if (!inBox(g))
                {
                    addGhostLinks
                    (
                        g, periodicLinks, wallLinks, haloLinks
                    );
                }
            }
        }
    }

    periodicRuns_ = mergePeriodicLinks(std::move(periodicLinks));

    wallRuns_.setSize(wallLinks.size());
    forAll(wallLinks, wi)
    {
        wallRuns_[wi] = mergeWallLinks(std::move(wallLinks[wi]));
    }

    if (domain_.decomposition().decomposed())
    {
        setHalos(haloLinks);
    }
}


template<class L, class Real>
void Foam::lbm::LbmSolver<L, Real>::setHalos
(
    List<std::vector<haloLink>>& haloLinks
)
{
    // Each process asks the owners of its ghosts' images for them (cell
    // and population), in the order of its ghost slots: population by
    // population, row by row, so that the packing and unpacking loops walk
    // through memory. The owners answer with their slots in that order
    PstreamBuffers buffers(Pstream::commsTypes::nonBlocking);
    forAll(haloLinks, proc)
    {
        std::vector<haloLink>& links = haloLinks[proc];
        if (links.empty())
        {
            continue;
        }
        std::sort
        (
            links.begin(), links.end(),
            [](const haloLink& a, const haloLink& b) { return a.ghost < b.ghost; }
        );
        labelList asked(4*label(links.size()));
        for (std::size_t k = 0; k < links.size(); ++k)
        {
            std::copy(links[k].image, links[k].image + 4, &asked[4*k]);
        }
        UOPstream os(proc, buffers);
        os << asked;
    }
    labelList receiveSizes;
    buffers.finishedSends(receiveSizes);

    const labelVector& o = domain_.offset();
    const std::ptrdiff_t bs = grid_.blockSize;
    halos_.clear();
    forAll(haloLinks, proc)
    {
        std::vector<std::ptrdiff_t> ghosts, images;
        for (const haloLink& lk : haloLinks[proc])
        {
            ghosts.push_back(lk.ghost);
        }
        if (receiveSizes[proc] > 0)
        {
            UIPstream is(proc, buffers);
            const labelList asked(is);
            for (label k = 0; k < asked.size(); k += 4)
            {
                images.push_back
                (
                    asked[k + 3]*bs
                  + grid_.index
                    (
                        asked[k] - o[0], asked[k + 1] - o[1], asked[k + 2] - o[2]
                    )
                );
            }
        }
        if (ghosts.size() || images.size())
        {
            halo h;
            h.proc = proc;
            h.ghosts = slotRuns(ghosts);
            h.images = slotRuns(images);
            h.nGhosts = ghosts.size();
            h.nImages = images.size();
            h.sendBuffer.resize(max(h.nGhosts, h.nImages));
            h.receiveBuffer.resize(h.sendBuffer.size());
            halos_.push_back(std::move(h));
        }
    }
}


template<class L, class Real>
std::vector<typename Foam::lbm::LbmSolver<L, Real>::slotRun>
Foam::lbm::LbmSolver<L, Real>::slotRuns
(
    const std::vector<std::ptrdiff_t>& slots
)
{
    std::vector<slotRun> runs;
    for (const std::ptrdiff_t s : slots)
    {
        if (runs.size() && s == runs.back().first + runs.back().second)
        {
            ++runs.back().second;
        }
        else
        {
            runs.push_back({s, 1});
        }
    }
    return runs;
}


template<class L, class Real>
template<bool ToBuffer>
void Foam::lbm::LbmSolver<L, Real>::copyRuns
(
    Real* __restrict__ f,
    const std::vector<slotRun>& runs,
    Real* __restrict__ buffer
)
{
    for (const slotRun& r : runs)
    {
        Real* __restrict__ p = f + r.first;
        const std::ptrdiff_t n = r.second;
        for (std::ptrdiff_t j = 0; j < n; ++j)
        {
            if (ToBuffer)
            {
                buffer[j] = p[j];
            }
            else
            {
                p[j] = buffer[j];
            }
        }
        buffer += n;
    }
}


namespace
{
    double secondsSince(const std::chrono::steady_clock::time_point& t0)
    {
        return std::chrono::duration<double>
        (
            std::chrono::steady_clock::now() - t0
        ).count();
    }
}


template<class L, class Real>
template<bool Fill>
Foam::label Foam::lbm::LbmSolver<L, Real>::startHalos()
{
    if (halos_.empty())
    {
        return 0;
    }
    const auto t0 = std::chrono::steady_clock::now();
    const label request = UPstream::nRequests();

    for (halo& h : halos_)
    {
        // Fill: the images go to the neighbour's ghosts; fix: back
        const std::ptrdiff_t nOut = Fill ? h.nImages : h.nGhosts;
        const std::ptrdiff_t nIn = Fill ? h.nGhosts : h.nImages;

        if (nIn)
        {
            UIPstream::read
            (
                Pstream::commsTypes::nonBlocking, h.proc,
                reinterpret_cast<char*>(h.receiveBuffer.data()),
                nIn*sizeof(Real)
            );
        }
        if (nOut)
        {
            copyRuns<true>
            (
                f_.data(), Fill ? h.images : h.ghosts, h.sendBuffer.data()
            );
            UOPstream::write
            (
                Pstream::commsTypes::nonBlocking, h.proc,
                reinterpret_cast<const char*>(h.sendBuffer.data()),
                nOut*sizeof(Real)
            );
        }
    }
    haloSeconds_ += secondsSince(t0);
    return request;
}


template<class L, class Real>
template<bool Fill>
void Foam::lbm::LbmSolver<L, Real>::finishHalos(const label request)
{
    if (halos_.empty())
    {
        return;
    }
    const auto t0 = std::chrono::steady_clock::now();
    UPstream::waitRequests(request);
    waitSeconds_ += secondsSince(t0);

    for (halo& h : halos_)
    {
        copyRuns<false>
        (
            f_.data(), Fill ? h.ghosts : h.images, h.receiveBuffer.data()
        );
    }
    haloSeconds_ += secondsSince(t0);
}


template<class L, class Real>
void Foam::lbm::LbmSolver<L, Real>::reduceOverProcesses(const bool measured)
{
    if (!domain_.decomposition().decomposed())
    {
        return;
    }
    const auto t0 = std::chrono::steady_clock::now();

    // One gather and scatter: the wall forces, then the watched sums and
    // extremes (minimum as a maximum of its negative)
    const label nw = wallForces_.size();
    List<scalar> sums(3*nw + 1, scalar(0));
    forAll(wallForces_, wi)
    {
        for (direction d = 0; d < 3; ++d)
        {
            sums[3*wi + d] = wallForces_[wi][d];
        }
    }
    if (measured)
    {
        sums[3*nw] = stats_.mass;
    }
    Pstream::listCombineGather(sums, plusEqOp<scalar>());
    Pstream::listCombineScatter(sums);
    forAll(wallForces_, wi)
    {
        wallForces_[wi] = vector(sums[3*wi], sums[3*wi + 1], sums[3*wi + 2]);
    }

    if (measured)
    {
        stats_.mass = sums[3*nw];
        List<scalar> extremes(3);
        extremes[0] = -stats_.rhoMin;
        extremes[1] = stats_.rhoMax;
        extremes[2] = stats_.u2Max;
        Pstream::listCombineGather(extremes, maxEqOp<scalar>());
        Pstream::listCombineScatter(extremes);
        stats_.rhoMin = -extremes[0];
        stats_.rhoMax = extremes[1];
        stats_.u2Max = extremes[2];
    }
    reduceSeconds_ += secondsSince(t0);
}


template<class L, class Real>
template<bool Fill>
void Foam::lbm::LbmSolver<L, Real>::boundaries()
{
    Real* __restrict__ f = f_.data();

    // The halos travel while the local periodic copies run
    const label request = startHalos<Fill>();

    const std::ptrdiff_t nPeriodic = periodicRuns_.size();
    const periodicRun* pr = periodicRuns_.data();

    #pragma omp parallel for schedule(static)
    for (std::ptrdiff_t k = 0; k < nPeriodic; ++k)
    {
        Real* __restrict__ g = f + pr[k].ghost;
        Real* __restrict__ im = f + pr[k].image;
        const std::ptrdiff_t n = pr[k].length;
        const std::ptrdiff_t s = pr[k].stride;
        // Contiguous runs (the ghost rows) apart: their copies vectorise
        if (s == 1)
        {
            if (Fill)
            {
                for (std::ptrdiff_t j = 0; j < n; ++j) { g[j] = im[j]; }
            }
            else
            {
                for (std::ptrdiff_t j = 0; j < n; ++j) { im[j] = g[j]; }
            }
        }
        else
        {
            const std::ptrdiff_t end = n*s;
            if (Fill)
            {
                for (std::ptrdiff_t j = 0; j < end; j += s) { g[j] = im[j]; }
            }
            else
            {
                for (std::ptrdiff_t j = 0; j < end; j += s) { im[j] = g[j]; }
            }
        }
    }

    finishHalos<Fill>(request);

    forAll(wallRuns_, wi)
    {
        const std::vector<wallRun>& runs = wallRuns_[wi];
        const std::ptrdiff_t nRuns = runs.size();
        const wallRun* wr = runs.data();

        double Fx = 0, Fy = 0, Fz = 0;

        #pragma omp parallel for schedule(static) reduction(+:Fx,Fy,Fz)
        for (std::ptrdiff_t k = 0; k < nRuns; ++k)
        {
            Real* __restrict__ in = f + wr[k].in;
            Real* __restrict__ gh = f + wr[k].ghost;
            const Real t = wr[k].term;
            const std::ptrdiff_t n = wr[k].length;

            // Post-collision populations leaving towards the wall come back
            // with the moving-wall term; the wall gets c_opp(i) (2 f* + t)
            // (the reference population 2 w_i rho0 left out: gauge pressure)
            double m = 0;
            if (Fill)
            {
                for (std::ptrdiff_t j = 0; j < n; ++j)
                {
                    const Real v = in[j];
                    gh[j] = v + t;
                    m += 2*double(v) + double(t);
                }
            }
            else
            {
                for (std::ptrdiff_t j = 0; j < n; ++j)
                {
                    const Real v = gh[j];
                    in[j] = v + t;
                    m += 2*double(v) + double(t);
                }
            }

            const int i = wr[k].dir;
            Fx -= L::c[i][0]*m;
            Fy -= L::c[i][1]*m;
            Fz -= L::c[i][2]*m;
        }

        wallForces_[wi] = vector(Fx, Fy, Fz);
    }
}


template<class L, class Real>
template<bool Odd, bool Forced>
void Foam::lbm::LbmSolver<L, Real>::kernel()
{
    const relaxationRates<Real> r{Real(rates_.omegaPlus), Real(rates_.omegaMinus)};
    const Real F[3] = {Real(force_.x()), Real(force_.y()), Real(force_.z())};

    // Watched quantities of the state entering this step
    const bool measure = (nSteps_ % statsInterval_ == 0);
    Real* f = f_.data();

    if (solid_.size() && solidPlanes_)
    {
        measure
      ? streamCollideAAPlanes<L, Real, Odd, Forced, true>
        (
            f, grid_, r, F, stats_, *solidPlanes_, planeMass_.data()
        )
      : streamCollideAAPlanes<L, Real, Odd, Forced, false>
        (
            f, grid_, r, F, stats_, *solidPlanes_, planeMass_.data()
        );
    }
    else if (solid_.size())
    {
        const std::ptrdiff_t bs = grid_.blockSize;
        const solidFields<Real> sf
        {
            solid_.data(),
            {solid_.data() + bs, solid_.data() + 2*bs, solid_.data() + 3*bs},
            {solidForce_.data(), solidForce_.data() + bs, solidForce_.data() + 2*bs}
        };
        measure
      ? streamCollideAA<L, Real, Odd, Forced, true, true>(f, grid_, r, F, stats_, &sf, solidRows_.data())
      : streamCollideAA<L, Real, Odd, Forced, false, true>(f, grid_, r, F, stats_, &sf, solidRows_.data());
    }
    else
    {
        measure
      ? streamCollideAA<L, Real, Odd, Forced, true>(f, grid_, r, F, stats_)
      : streamCollideAA<L, Real, Odd, Forced, false>(f, grid_, r, F, stats_);
    }

    if (measure)
    {
        stats_.step = nSteps_;
    }
}


// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * * //

template<class L, class Real>
Foam::lbm::LbmSolver<L, Real>::LbmSolver
(
    const latticeDomain& domain,
    const List<vector>& wallU,
    const relaxationRates<scalar>& rates,
    const vector& force
)
:
    lbmSolver(domain, wallU, rates, force),
    grid_(),
    f_(),
    snapshot_(),
    nSteps_(0),
    snapshotSteps_(-1),
    statsInterval_(1),
    stats_(),
    wallForces_(domain.walls().size(), Zero)
{
    setGrid();
    f_.resize(std::size_t(L::Q)*grid_.blockSize);
    setLinks();
}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * * //

template<class L, class Real>
Foam::word Foam::lbm::LbmSolver<L, Real>::precision() const
{
    return std::is_same<Real, float>::value ? "single" : "double";
}


template<class L, class Real>
void Foam::lbm::LbmSolver<L, Real>::initialise
(
    const scalar rho,
    const vector& u
)
{
    const label n = domain_.nLocalCells();
    initialise(scalarField(n, rho), vectorField(n, u));
}


template<class L, class Real>
void Foam::lbm::LbmSolver<L, Real>::initialise
(
    const scalarField& rho,
    const vectorField& u
)
{
    const std::ptrdiff_t bs = grid_.blockSize;
    Real* __restrict__ f = f_.data();

    // Zero everything, ghosts included
    const std::ptrdiff_t len = std::ptrdiff_t(f_.size());
    #pragma omp parallel for schedule(static)
    for (std::ptrdiff_t k = 0; k < len; ++k)
    {
        f[k] = 0;
    }

    #pragma omp parallel for collapse(2) schedule(static)
    for (int z = 0; z < grid_.nz; ++z)
    {
        for (int y = 0; y < grid_.ny; ++y)
        {
            for (int x = 0; x < grid_.nx; ++x)
            {
                const label c = x + grid_.nx*(y + label(grid_.ny)*z);
                const scalar r = rho[c];

                // Pre-collision velocity such that (j + F/2)/rho = u
                const vector v = u[c] - 0.5*force_/r;
                const scalar v2 = magSqr(v);
                const std::ptrdiff_t idx = grid_.index(x, y, z);

                for (int i = 0; i < L::Q; ++i)
                {
                    const scalar cu =
                        L::c[i][0]*v.x() + L::c[i][1]*v.y() + L::c[i][2]*v.z();
                    const scalar feq =
                        L::w[i]*r*(1 + 3*cu + 4.5*cu*cu - 1.5*v2);
                    f[i*bs + idx] = Real(feq - L::w[i]);
                }
            }
        }
    }

    nSteps_ = 0;
    snapshotSteps_ = -1;
    wallForces_ = Zero;
}


template<class L, class Real>
void Foam::lbm::LbmSolver<L, Real>::moments
(
    scalarField& rho,
    vectorField& u
) const
{
    const label n = domain_.nLocalCells();
    rho.setSize(n);
    u.setSize(n);

    const std::ptrdiff_t bs = grid_.blockSize;
    const Real* __restrict__ f = f_.data();

    // After an odd number of steps the populations of time t at x are
    // those the next (odd) step will read: slot opp(i) of x - c_i, ghosts
    // included; else they sit in slot i of x. Both are pre-collision, with
    // momentum rho u - F/2.
    const bool swapped = (nSteps_ % 2 == 1);
    const vector halfF = 0.5*force_;

    std::ptrdiff_t source[L::Q];
    for (int i = 0; i < L::Q; ++i)
    {
        source[i] =
            swapped
          ? opposite(i)*bs - grid_.shift(L::c[i][0], L::c[i][1], L::c[i][2])
          : i*bs;
    }

    #pragma omp parallel for collapse(2) schedule(static)
    for (int z = 0; z < grid_.nz; ++z)
    {
        for (int y = 0; y < grid_.ny; ++y)
        {
            for (int x = 0; x < grid_.nx; ++x)
            {
                const std::ptrdiff_t idx = grid_.index(x, y, z);
                scalar r = 0;
                vector j = Zero;

                for (int i = 0; i < L::Q; ++i)
                {
                    const scalar fi = scalar(f[source[i] + idx]) + L::w[i];
                    r += fi;
                    j += fi*vector(L::c[i][0], L::c[i][1], L::c[i][2]);
                }

                const label c = x + grid_.nx*(y + label(grid_.ny)*z);
                rho[c] = r;
                u[c] = (j + halfF)/r;
            }
        }
    }
}


template<class L, class Real>
Foam::labelVector Foam::lbm::LbmSolver<L, Real>::findBadCell
(
    const scalar rhoMin,
    const scalar rhoMax
) const
{
    const std::ptrdiff_t bs = grid_.blockSize;
    const Real* f = f_.data();

    for (int z = 0; z < grid_.nz; ++z)
    {
        for (int y = 0; y < grid_.ny; ++y)
        {
            for (int x = 0; x < grid_.nx; ++x)
            {
                const std::ptrdiff_t idx = grid_.index(x, y, z);

                // The slot permutation does not change the sum
                scalar r = 1;
                for (int i = 0; i < L::Q; ++i)
                {
                    r += scalar(f[i*bs + idx]);
                }

                if (!std::isfinite(r) || r < rhoMin || r > rhoMax)
                {
                    return labelVector(x, y, z);
                }
            }
        }
    }

    return labelVector(-1, -1, -1);
}


template<class L, class Real>
void Foam::lbm::LbmSolver<L, Real>::step()
{
    const bool forced = magSqr(force_) > 0;
    const bool measured = (nSteps_ % statsInterval_ == 0);

    if (nSteps_ % 2 == 0)
    {
        forced ? kernel<false, true>() : kernel<false, false>();
        boundaries<true>();
    }
    else
    {
        forced ? kernel<true, true>() : kernel<true, false>();
        boundaries<false>();
    }
    reduceOverProcesses(measured);
    ++nSteps_;
}


template<class L, class Real>
void Foam::lbm::LbmSolver<L, Real>::enableSolid()
{
    if (!solid_.size())
    {
        solid_.resize(std::size_t(4)*grid_.blockSize);
        solidForce_.resize(std::size_t(3)*grid_.blockSize);
        solidRows_.assign(std::size_t(grid_.ny)*grid_.nz, 1);
        planeMass_.assign(grid_.nz, 0.0);
    }
}


template<class L, class Real>
void Foam::lbm::LbmSolver<L, Real>::snapshot()
{
    snapshot_.copy(f_);
    snapshotSteps_ = nSteps_;
}


template<class L, class Real>
void Foam::lbm::LbmSolver<L, Real>::restoreSnapshot()
{
    if (snapshotSteps_ < 0)
    {
        FatalErrorInFunction
            << "No snapshot to restore" << abort(FatalError);
    }
    f_.copy(snapshot_);
    nSteps_ = snapshotSteps_;
}


template<class L, class Real>
void Foam::lbm::LbmSolver<L, Real>::write(Ostream& os) const
{
    lbmStateHeader h;
    h.lattice = L::name;
    h.precision = precision();
    h.cells = domain_.n();
    if (domain_.decomposition().decomposed())
    {
        h.blocks = domain_.decomposition().blocks();
        h.offset = domain_.offset();
    }
    h.nSteps = nSteps_;
    h.wallForces = wallForces_;
    h.write(os);
    binaryState::writeBlock(os, "populations", f_.data(), f_.size());
}


template<class L, class Real>
void Foam::lbm::LbmSolver<L, Real>::read(Istream& is)
{
    lbmStateHeader h;
    h.read(is);
    const boxDecomposition& dec = domain_.decomposition();
    if (dec.decomposed() && !h.decomposed())
    {
        FatalIOErrorInFunction(is)
            << "A state written by a serial run (or a corrupt one): a"
            << " parallel run continues its own processor*/ states only."
            << nl << "    Convert a serial state with decomposeState,"
            << " continue it with a serial run, or start the parallel run"
            << " from the start time" << exit(FatalIOError);
    }
    if (!dec.decomposed() && h.decomposed())
    {
        FatalIOErrorInFunction(is)
            << "The saved state is block " << h.offset << " of a split "
            << h.blocks << ", written by a parallel run; this run is"
            << " serial." << nl << "    Join the processors' states with"
            << " decomposeState -reconstruct, or continue with mpirun -np "
            << h.blocks.x()*h.blocks.y()*h.blocks.z()
            << " lbmDemFoam -parallel" << exit(FatalIOError);
    }
    if (h.blocks != dec.blocks() || h.offset != domain_.offset())
    {
        FatalIOErrorInFunction(is)
            << "The saved state is block " << h.offset << " of a split "
            << h.blocks << "; this run splits the lattice into "
            << dec.blocks() << " (system/" << boxDecomposition::dictName
            << ")." << nl << "    Restart with the decomposition of the"
            << " saved run, or change it: decomposeState -reconstruct,"
            << " then decomposeState with the new one"
            << exit(FatalIOError);
    }
    wallForces_ = h.wallForces;

    if
    (
        h.lattice != L::name || h.precision != precision()
     || h.cells != domain_.n()
    )
    {
        FatalIOErrorInFunction(is)
            << "The saved state is for lattice " << h.lattice
            << ", precision " << h.precision << ", cells " << h.cells
            << "; the case selects " << L::name << ", " << precision()
            << ", " << domain_.n() << nl
            << "    Restart with the settings of the saved run, or start"
            << " from the start time" << exit(FatalIOError);
    }

    binaryState::readBlock(is, "populations", f_.data(), f_.size());

    nSteps_ = h.nSteps;
    snapshotSteps_ = -1;
}


// ************************************************************************* //
