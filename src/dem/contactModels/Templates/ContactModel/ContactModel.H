/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::dem::ContactModel

Description
    The contact kernel, templated on the normal force law. For every
    listed pair i < j with overlap delta = r_i + r_j - |d| > 0 (d = x_i -
    x_j, minimum image; n = d/|d|):

    - relative velocity of the contact points
      v_r = v_i - v_j - (r_i omega_i + r_j omega_j) x n,
      normal part v_n = v_r.n, tangential part v_t = v_r - v_n n;
    - normal force F_n = Law(delta, v_n, m_eff, r_eff) along n (positive
      repulsive), clipped at zero if clipNormalForce;
    - Cundall-Strack tangential spring: the stored displacement xi is
      projected on the current tangent plane and rescaled to its previous
      length (a rotation; a series in the small turn of a step), then
      xi += v_t dt; F_t = -k_t xi - gamma_t v_t;
      if |F_t| > mu |F_n|, F_t is scaled to mu |F_n| and xi reset to
      -(F_t + gamma_t v_t)/k_t (the cap applies to spring plus dashpot,
      as in LAMMPS; LIGGGHTS caps the spring part only);
    - torques -r_i n x F_t on i and -r_j n x F_t on j;
    - optional rolling resistance (constant directional torque):
      M = -mu_r r_eff |F_n| w/|w|, w the tangential part of omega_i -
      omega_j (a model that may chatter when w is near zero);
    - a pair out of contact has its history reset to zero.

    Walls are treated in the same pass with n the wall normal into the box,
    the wall velocity U, m_eff = m_i, r_eff = r_i.

    Threads: each owns a contiguous range of particles (neighbourList);
    forces on particles of other ranges are kept per thread and added by
    the owner in a fixed order afterwards, so the result does not depend on
    timing.

    The kernel runs over the particles i of the thread's range and calls,
    for each, pairContacts (its listed neighbours) and wallContacts (the
    walls), both inlined into it; contact is the force of one contact.

SourceFiles
    ContactModel.C (included: templates, instantiated by each model)

\*---------------------------------------------------------------------------*/

#ifndef ContactModel_H
#define ContactModel_H

#include "contactModel.H"
#include "List.H"
#include <vector>
#include <cmath>
#include <omp.h>

namespace Foam
{
namespace dem
{

/*---------------------------------------------------------------------------*\
                        Class ContactModel Declaration
\*---------------------------------------------------------------------------*/

template<class Law>
class ContactModel
:
    public contactModel
{
public:

    typedef typename Law::params params;


private:

    //- Force and torque on a particle of another thread range
    struct spill
    {
        label j;
        vector F;
        vector T;
    };

    //- Particle i of the kernel's loop, read once for its pair and wall
    //  contacts
    struct particleI
    {
        label i;
        vector x;
        vector v;
        vector w;
        scalar r;
        scalar m;
    };

    //- One thread's pass of the kernel: the arrays and the step, read
    //  once from the contactData (loop invariants, kept in registers),
    //  its particle range, where the forces on other ranges and on the
    //  walls go, and what it counts. The largest overlap/D is the pair
    //  (ovDelta, ovD) of the largest ratio, compared by
    //  cross-multiplication (no division per contact)
    struct threadPass
    {
        const vector* __restrict__ x;
        const vector* __restrict__ v;
        const vector* __restrict__ w;
        const scalar* __restrict__ r;
        const scalar* __restrict__ m;
        vector* __restrict__ f;
        vector* __restrict__ tq;
        const label* __restrict__ off;
        const label* __restrict__ nbr;
        vector* __restrict__ hist;
        const boxDomain::periodicImage image;
        const scalar dt;
        const bool update;
        const label nWalls;
        const labelList& ts;
        const label i0;
        const label i1;
        //- Particles below nOwned are this process's; the others are
        //  ghost copies (a decomposed run), whose forces are not kept
        const label nOwned;
        const label* __restrict__ id;
        std::vector<std::vector<spill>>& sp;
        std::vector<vector>& wf;
        label np;
        label nw;
        scalar ovDelta;
        scalar ovD;
    };


    // Private Data

        //- The force law
        const Law law_;

        //- Particle-particle parameters
        const params pair_;

        //- Parameters of each wall
        List<params> wall_;

        //- Rolling resistance is on somewhere
        bool rolling_;

        //- Wall names (for print)
        wordList wallNames_;

        //- Per-thread buffers: spills by source and destination thread,
        //  wall forces and statistics
        mutable std::vector<std::vector<std::vector<spill>>> spills_;
        mutable std::vector<std::vector<vector>> threadWallForce_;
        mutable std::vector<label> nPair_;
        mutable std::vector<label> nWall_;
        mutable std::vector<scalar> maxOv_;


    // Private Member Functions

        template<bool Clip, bool Roll>
        inline void contact
        (
            const params& p,
            const vector& n,
            const scalar delta,
            const scalar meff,
            const scalar reff,
            const vector& vr,
            const vector& wRel,
            const scalar dt,
            const bool update,
            vector& h,
            vector& F,
            vector& Tt,
            vector& M
        ) const;

        //- Contacts of particle p with its listed neighbours: the force
        //  and torque on p summed into fi, ti, those on a neighbour
        //  applied (own range) or kept for its thread (spill)
        template<bool Clip, bool Roll>
        inline void pairContacts
        (
            threadPass& tp,
            const particleI& p,
            vector& fi,
            vector& ti
        ) const;

        //- Contacts of particle p with the walls, summed into fi, ti
        template<bool Clip, bool Roll>
        inline void wallContacts
        (
            const contactData& s,
            threadPass& tp,
            const particleI& p,
            vector& fi,
            vector& ti
        ) const;

        //- All contacts of thread t's particle range
        template<bool Clip, bool Roll>
        void kernel(contactData& s, const int t) const;


public:

    // Constructors

        ContactModel(const dictionary& dict, const boxDomain& domain);


    //- Destructor
    virtual ~ContactModel() = default;


    // Member Functions

        const Law& law() const { return law_; }
        const params& pairParams() const { return pair_; }
        const params& wallParams(const label wi) const { return wall_[wi]; }

        virtual void prepare(const int nThreads, const label nWalls) const;
        virtual void threadForces(contactData& data, const int t) const;
        virtual void applySpills(contactData& data, const int t) const;
        virtual void mergeStatistics(contactData& data) const;

        virtual scalar contactTime
        (
            const scalar m1,
            const scalar r1,
            const scalar m2,
            const scalar r2
        ) const
        {
            return law_.contactTime
            (
                pair_, m1*m2/(m1 + m2), r1*r2/(r1 + r2)
            );
        }

        virtual scalar wallContactTime
        (
            const label wallI,
            const scalar m,
            const scalar r
        ) const
        {
            return law_.contactTime(wall_[wallI], m, r);
        }

        virtual bool rolling() const { return rolling_; }

        virtual void print(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace dem
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "ContactModel.C"
#endif

#endif

// ************************************************************************* //
