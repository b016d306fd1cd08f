/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Namespace
    Foam::dem::particleFile

Description
    The initial particle file of a case, <startTime>/particles/initial: an
    ASCII OpenFOAM dictionary that createParticles writes and that a user
    may write by hand.

Usage
    \verbatim
    FoamFile { version 2.0; format ascii; class dictionary; object initial; }

    diameter    2(1e-4 1e-4);                           // m
    position    2((2e-4 5e-4 5e-4) (4e-4 5e-4 5e-4));   // m
    velocity    2((0.1 0 0) (-0.1 0 0));                // m/s, optional
    omega       2((0 0 0) (0 0 0));                     // 1/s, optional
    \endverbatim

SourceFiles
    particleFile.C

\*---------------------------------------------------------------------------*/

#ifndef particleFile_H
#define particleFile_H

#include "particleCloud.H"
#include "dictionary.H"
#include "fileName.H"

namespace Foam
{
namespace dem
{
namespace particleFile
{

//- Read the file into the cloud (sizes, ids, radii, positions,
//  velocities; masses are set by the caller). Returns the dictionary read,
//  for messages that name its entries.
dictionary read(const fileName& path, particleCloud& cloud);

//- Write the cloud (in id order) as an initial particle file
void write
(
    const fileName& path,
    const particleCloud& cloud,
    const string& note = string()
);

} // End namespace particleFile
} // End namespace dem
} // End namespace Foam

#endif

// ************************************************************************* //
