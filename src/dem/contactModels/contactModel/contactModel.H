/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::dem::contactModel

Description
    Run-time selected contact model of the particle module: computes the
    contact forces and torques of all particle pairs of the neighbour list
    and of all particle-wall contacts in one pass, and gives the contact
    time that sets the time step.

    A model is a normal force law (linear spring-dashpot, Hertz-Mindlin)
    plugged into the common kernel ContactModel<Law>, which adds the
    Cundall-Strack tangential spring (history rotated into the current
    tangent plane, Coulomb cap mu |F_n|, reset to the cap when sliding),
    the optional rolling resistance and the optional clipping of the
    normal force at zero, each compiled in only when selected.

    Each model registers itself (addToRunTimeSelectionTable), in the way of
    LAMMPS pair styles: one source file per model.

Usage
    In constant/particlesProperties:
    \verbatim
    contactModel
    {
        type            linear;     // linear | hertzMindlin
        ...                         // parameters of the model
        clipNormalForce no;         // F_n = max(F_n, 0) if yes
    }
    \endverbatim

    Walls (constant/boxProperties) use the same parameters unless the
    model's 'wallContact' sub-dictionary overrides some of them for a wall:
    \verbatim
    contactModel
    {
        type            linear;
        kn              1000;
        restitution     0.7;
        mu              0.5;
        wallContact
        {
            top         { mu 0.3; }     // by wall name
        }
    }
    \endverbatim

SourceFiles
    contactModel.C

\*---------------------------------------------------------------------------*/

#ifndef contactModel_H
#define contactModel_H

#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "autoPtr.H"
#include "boxDomain.H"
#include "vector.H"
#include "labelList.H"

namespace Foam
{
namespace dem
{

/*---------------------------------------------------------------------------*\
                          Struct contactData Declaration
\*---------------------------------------------------------------------------*/

//- What the contact kernels read and write: raw arrays of the particle
//  cloud and the neighbour list, and the statistics of the pass
struct contactData
{
    // Particles
    label n = 0;
    const vector* x = nullptr;
    const vector* v = nullptr;
    const vector* omega = nullptr;
    const scalar* radius = nullptr;
    const scalar* mass = nullptr;
    vector* f = nullptr;
    vector* torque = nullptr;

    // The first nOwned particles are this process's; in a decomposed run
    // the rest are ghost copies of other processes' particles: their pairs
    // with each other and their walls are skipped, and a pair of an own
    // particle and a ghost is counted on the process of the lower id
    label nOwned = 0;
    const label* id = nullptr;

    // Neighbour list
    const label* offsets = nullptr;
    const label* nbr = nullptr;
    vector* history = nullptr;
    const labelList* threadStart = nullptr;

    // The box's minimum-image rule
    boxDomain::periodicImage image{Zero, Zero};

    // Walls: axis, position, inward sign, velocity, history per particle
    label nWalls = 0;
    const label* wallAxis = nullptr;
    const scalar* wallPos = nullptr;
    const scalar* wallSign = nullptr;
    const vector* wallU = nullptr;
    vector* const* wallHistory = nullptr;

    // Step
    scalar dt = 0;
    bool updateHistory = true;

    // Results of the pass
    label nPairContacts = 0;
    label nWallContacts = 0;
    scalar maxOverlapRatio = 0;     // overlap/D of the smaller sphere
    vector* wallForce = nullptr;    // force of the particles on each wall
};


/*---------------------------------------------------------------------------*\
                        Class contactModel Declaration
\*---------------------------------------------------------------------------*/

class contactModel
{
protected:

    // Protected Data

        //- The model dictionary
        const dictionary dict_;

        //- Clip the normal force at zero
        const bool clip_;


public:

    //- Runtime type information
    TypeName("contactModel");


    // Declare run-time constructor selection table

        declareRunTimeSelectionTable
        (
            autoPtr,
            contactModel,
            dictionary,
            (const dictionary& dict, const boxDomain& domain),
            (dict, domain)
        );


    // Constructors

        contactModel(const dictionary& dict, const boxDomain& domain);


    //- Select from the contactModel sub-dictionary of the particle
    //  dictionary
    static autoPtr<contactModel> New
    (
        const dictionary& particlesDict,
        const boxDomain& domain
    );


    //- Destructor
    virtual ~contactModel() = default;


    // Member Functions

        const dictionary& dict() const { return dict_; }

        bool clipNormalForce() const { return clip_; }

        //- Forces and torques of all contacts, added to data.f and
        //  data.torque (pairs and walls in one pass; a parallel region)
        void forces(contactData& data) const;


        // The pass by parts, for a caller that runs the parallel region
        // (the thread ranges are data.threadStart)

            //- Size the per-thread buffers (serial, before the region)
            virtual void prepare(const int nThreads, const label nWalls)
                const = 0;

            //- Thread t: the pairs of its particles and their walls; forces
            //  on particles of other ranges are kept for applySpills
            virtual void threadForces(contactData& data, const int t)
                const = 0;

            //- Thread t, after a barrier: add the forces that the other
            //  threads kept for its particles, in thread order
            virtual void applySpills(contactData& data, const int t)
                const = 0;

            //- Serial, after the region: the statistics of all threads
            virtual void mergeStatistics(contactData& data) const = 0;

        //- Contact time of two spheres (s)
        virtual scalar contactTime
        (
            const scalar m1,
            const scalar r1,
            const scalar m2,
            const scalar r2
        ) const = 0;

        //- Contact time of a sphere with a wall (s)
        virtual scalar wallContactTime
        (
            const label wallI,
            const scalar m,
            const scalar r
        ) const = 0;

        //- True if rolling resistance is on for some contact
        virtual bool rolling() const = 0;

        //- Describe the model and its parameters
        virtual void print(Ostream& os) const = 0;
};


// * * * * * * * * * * * * * * * Helper Functions * * * * * * * * * * * * * //

//- The dictionary where a contact parameter of a wall is read: the wall's
//  'contact' overrides (if it has the key) or the model dictionary, so
//  messages name the right file and line
const dictionary& parameterDict
(
    const dictionary& modelDict,
    const dictionary* wallDict,
    const word& key
);

//- The contact overrides of wall wallI in modelDict's 'wallContact'
//  (nullptr if none); unknown wall names there are refused
const dictionary* wallContactDict
(
    const dictionary& modelDict,
    const boxDomain& domain,
    const label wallI
);

//- Damping ratio from a restitution coefficient (linear spring-dashpot)
scalar dampingRatio(const scalar e);


} // End namespace dem
} // End namespace Foam

#endif

// ************************************************************************* //
