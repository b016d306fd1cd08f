/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::lbm::solidPlaneSource

Description
    Supplier of the solid fields plane by plane, in the solver precision
    Real, for the kernel that sweeps the lattice by planes
    (streamCollideAAPlanes): the fields of a plane are made just before its
    sweep and its forces taken just after, by the same thread, while they
    are in its cache. A coupling implements it; the fluid calls it.

\*---------------------------------------------------------------------------*/

#ifndef lbm_solidPlaneSource_H
#define lbm_solidPlaneSource_H

namespace Foam
{
namespace lbm
{

/*---------------------------------------------------------------------------*\
                      Class solidPlaneSource Declaration
\*---------------------------------------------------------------------------*/

template<class Real>
class solidPlaneSource
{
public:

    virtual ~solidPlaneSource() = default;

    //- Before the calling thread sweeps plane z: the solid fields of that
    //  plane in a buffer of the calling thread, 7 arrays of nx ny values
    //  indexed x + nx y: B, u_x, u_y, u_z, and the force on the solid
    //  (x, y, z) that the kernel writes where B > 0; and solidRows[y],
    //  nonzero for the rows with solid (only those rows' fields are read
    //  and their forces written)
    virtual Real* beginPlane(const int z, const char*& solidRows) = 0;

    //- After the calling thread has swept plane z: the forces are in the
    //  buffer that beginPlane returned
    virtual void endPlane(const int z) = 0;
};


} // End namespace lbm
} // End namespace Foam

#endif

// ************************************************************************* //
