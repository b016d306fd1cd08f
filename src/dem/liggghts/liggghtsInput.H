/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::dem::liggghtsInput

Description
    Writes the set-up of a demSolver (box, walls, linear contact model,
    particles, time step) as a LIGGGHTS 3.8 input: a LAMMPS data file
    (atom_style sphere) and an input script, for cross-checks and
    benchmarks against the peer code. Nothing of LIGGGHTS is linked or
    copied; the script drives the installed binary.

    The mapping (LIGGGHTS model hooke/stiffness, tangential history):
    - kn, kt, coefficientFriction per type pair: particles are type 1, the
      walls types 2, 3, ... (their own parameters);
    - damping gamman (1/s, mass-scaled: c_n = m_eff gamman): exact for a
      contact model given with gammaN; a model given by restitution or
      dampingRatio has one c_n/m_eff only for equal spheres, so it is
      converted for monodisperse particles and refused otherwise;
    - tangential damping gammat = tangentialDamping gamman (LIGGGHTS damps
      sticking contacts only; it is 'off' when tangentialDamping is 0);
    - clipNormalForce -> limitForce on; rolling resistance -> rolling
      friction cdt;
    - walls: primitive planes with 'shear' for a moving plate (one
      velocity component), store_force for the plate stress.

    Outputs of the script (unless timing only): liggghts_plates.dat (means
    of the wall forces on the particles and of the contact count, as
    fix ave/time) and liggghts_track.dat (chosen particles every step).

    write() writes the data file (writeData) and the script (writeScript:
    the header, the type-pair properties, the pair style, the walls, the
    outputs and the runs).

SourceFiles
    liggghtsInput.C

\*---------------------------------------------------------------------------*/

#ifndef liggghtsInput_H
#define liggghtsInput_H

#include "demSolver.H"
#include "fileName.H"
#include "scalarMatrices.H"

namespace Foam
{
namespace dem
{

namespace contactModels
{
    class linear;
}

/*---------------------------------------------------------------------------*\
                        Class liggghtsInput Declaration
\*---------------------------------------------------------------------------*/

class liggghtsInput
{
public:

    struct settings
    {
        //- Steps to run
        label nSteps = 1000;

        //- Steps between samples and between written means
        label sampleInterval = 10;
        label writeInterval = 1000;

        //- Particle ids written every step
        labelList track;

        //- Steps between thermo lines
        label thermoInterval = 1000;

        //- Steps run before the timed run (timing only)
        label warmupSteps = 0;

        //- No output: for timing
        bool timing = false;
    };


private:

    const demSolver& solver_;

    //- gamman of each type pair (1 + nWalls types)
    scalarSquareMatrix gammaN_;


    // Private Member Functions

        //- The solver's contact model (linear, checked at construction)
        const contactModels::linear& linearContact() const;

        //- The data file: box, particles and their velocities
        void writeData(const fileName& file) const;

        //- The input script, in the sections below
        void writeScript(const fileName& file, const settings& s) const;

        //- Contact parameters per type pair (fix property/global)
        void writeProperties(Ostream& os, const bool rolling) const;

        //- One fix wall/gran per wall (a moving one with 'shear')
        void writeWalls
        (
            Ostream& os,
            const string& model,
            const string& modelSettings,
            const bool timing
        ) const;

        //- The plate forces, contact count and tracked particles
        void writeOutputs(Ostream& os, const settings& s) const;


public:

    //- Check that the set-up maps onto LIGGGHTS (fatal error otherwise)
    explicit liggghtsInput(const demSolver& solver);

    //- Write dir/data.lmp and dir/in.lmp
    void write(const fileName& dir, const settings& s) const;
};


} // End namespace dem
} // End namespace Foam

#endif

// ************************************************************************* //
