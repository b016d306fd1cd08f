/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Description
    STREAM-style memory bandwidth of this machine, measured with the thread
    count of the kernels: copy b[i] = a[i] counted as 16 bytes per element
    (read plus write, as STREAM counts it), and an in-place update
    a[i] = s a[i] + t (16 bytes, no write-allocate). Best of the repeats.

\*---------------------------------------------------------------------------*/

#ifndef memoryBandwidth_H
#define memoryBandwidth_H

#include <cstddef>

namespace Foam
{
namespace lbm
{

struct bandwidth
{
    double copy;        //!< bytes/s, STREAM copy
    double update;      //!< bytes/s, in-place read-modify-write
};

//- Measure with arrays of nBytes each
bandwidth measureBandwidth(const std::size_t nBytes, const int repeats);

} // End namespace lbm
} // End namespace Foam

#endif

// ************************************************************************* //
