/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::contactClusters

Group
    grpLbmDemFunctionObjects

Description
    Clusters of touching particles: the connected components of the graph
    of touching particle pairs (overlap > 0, periodic images included, so
    a cluster may wrap around the box), found by union-find with path
    halving and union by size (O(N + C)). Walls do not join clusters.

    C_max = N_pc/N_ps: the particles in the largest cluster over all
    particles (as in Zhang et al.). Also the number of clusters of two or
    more particles and their mean size.

    Means over the steps executed since the last write.

    Output: postProcessing/<name>/<startTime>/<name>.dat with columns
    \verbatim
    # Time  Cmax  largest  clusters  meanSize
    \endverbatim

Usage
    \verbatim
    clusters
    {
        type            contactClusters;
        libs            (demFunctionObjects);
        writeControl    timeStep;
        writeInterval   100;
    }
    \endverbatim

    \table
        Property      | Description                     | Required | Default
        type          | contactClusters                 | yes |
        libs          | (demFunctionObjects)            | yes |
        module        | the particle module             | no  | particles
        writePrecision| digits in the .dat file         | no  | 6
        log           | also print to the log           | no  | yes
    \endtable

SourceFiles
    contactClusters.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_contactClusters_H
#define functionObjects_contactClusters_H

#include "demFunctionObject.H"
#include "labelPair.H"

namespace Foam
{
namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                        Class contactClusters Declaration
\*---------------------------------------------------------------------------*/

class contactClusters
:
    public demFunctionObject
{
    // Private Member Functions

        virtual void writeFileHeader(Ostream& os) const;

        //- Cmax, largest, clusters, mean size of the current state
        virtual scalarList sample() const;


public:

    //- Runtime type information
    TypeName("contactClusters");


    // Constructors

        contactClusters
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~contactClusters() = default;


    // Member Functions

        //- Cluster size of every particle's cluster root: sizes of the
        //  clusters of n particles linked by the pairs (union-find)
        static labelList clusterSizes
        (
            const label n,
            const UList<labelPair>& pairs
        );

        virtual bool write();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

#endif

// ************************************************************************* //
