/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::coupling::ImprintPlanes

Description
    The adapter between the imprint and the fluid's sweep by planes: a
    solidPlaneSource in the solver precision Real. Just before the kernel
    sweeps plane z, the calling thread covers the plane's sphere parts
    (sphereCover) and writes the plane's solid fields into its own
    plane-sized buffer (imprintFields); just after, it takes the forces of
    the plane's parts from the same buffer, while it is in its cache.

    Per thread: the buffer of the plane's solid fields (7 arrays of nx ny:
    B, u_x, u_y, u_z, the force x, y, z), the inverse of each cell's sum of
    fractions (1 where uncovered), the plane's rows with solid, and the
    seconds spent in beginPlane and endPlane (kept 8 values apart, a cache
    line, so that threads do not share one).

SourceFiles
    ImprintPlanes.C

\*---------------------------------------------------------------------------*/

#ifndef coupling_ImprintPlanes_H
#define coupling_ImprintPlanes_H

#include "imprintFields.H"
#include "solidPlaneSource.H"
#include <vector>

namespace Foam
{
namespace coupling
{

/*---------------------------------------------------------------------------*\
                        Class ImprintPlanes Declaration
\*---------------------------------------------------------------------------*/

template<class Real>
class ImprintPlanes
:
    public lbm::solidPlaneSource<Real>
{
    // Private Data

        //- The geometry and the fields of the imprint
        sphereCover& cover_;
        imprintFields& fields_;

        //- Per thread: the solid fields of its plane
        std::vector<std::vector<Real>> planeFields_;

        //- Per thread: the inverse of the sums of fractions of its plane
        std::vector<std::vector<double>> planeGamma_;

        //- Per thread: the rows of its plane with solid (ny)
        std::vector<std::vector<char>> planeRows_;

        //- Per thread: seconds in beginPlane and endPlane (8 apart)
        std::vector<double> sweepSeconds_;


public:

    // Constructors

        ImprintPlanes(sphereCover& cover, imprintFields& fields);


    // Member Functions

        //- Room for nThreads threads
        void prepare(const int nThreads);

        //- Mean seconds per thread spent imprinting and taking forces
        //  inside the kernel's sweeps since the last call
        void sweepSeconds(double& imprinting, double& forces);


        // lbm::solidPlaneSource

            virtual Real* beginPlane(const int z, const char*& solidRows);
            virtual void endPlane(const int z);
};


} // End namespace coupling
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#ifdef NoRepository
    #include "ImprintPlanes.C"
#endif

#endif

// ************************************************************************* //
