/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::functionObjects::suspensionStress

Group
    grpLbmDemFunctionObjects

Description
    Stresses on the two plates of a sheared suspension (the walls on both
    faces of the gap direction), by part and in total:
    - fluid: momentum exchange of the lattice with the wall;
    - contact: DEM contacts of the particles with the plate (mean over the
      DEM sub-steps of the step);
    - lubrication: the lubrication correction between particles and the
      plate (zero unless the coupling uses one).
    The shear stress tau is the traction along the relative motion of the
    plates, positive when it resists that motion; the normal stress P is
    positive when the suspension pushes on the plate. From the mean of the
    two plates: the shear rate gammadot = |U_top - U_bottom|/H, the
    relative viscosity eta_r = tau/(mu_f gammadot), and with the particle
    pressure P_p (contact + lubrication normal stress), the friction
    coefficient mu_e = tau/P_p and viscous number I_v = mu_f gammadot/P_p
    of Boyer et al. (2011).

    With the Stokes-limit similarity (shearCellSetup) the point is run with
    eta_f and k_n lowered by s: the stresses are then written for the
    physical point, times stressScale = 1/s (the ratios eta_r, mu_e and
    I_v are the same for both).

    With steadyState, the run stops (writing its state) once the mean of
    eta_r over the last window differs from the mean over the window before
    by less than the tolerance, relative; the log says so ("steady state
    reached").

    Output: postProcessing/<name>/<startTime>/<name>.dat with columns
    \verbatim
    # Time  <wall>_tauFluid <wall>_tauContact <wall>_tauLub <wall>_tau
    #       <wall>_PFluid <wall>_PContact <wall>_PLub <wall>_P   (each wall, Pa)
    #       gammaDot eta_r mu_e I_v
    \endverbatim

Usage
    \verbatim
    stress
    {
        type            suspensionStress;
        libs            (couplingFunctionObjects);
        writeControl    timeStep;
        writeInterval   10;
        stressScale     1;
        steadyState     { from 0.00095; window 0.00095; tolerance 0.02; }
    }
    \endverbatim

    \table
        Property      | Description                     | Required | Default
        type          | suspensionStress                     | yes |
        libs          | (couplingFunctionObjects)       | yes |
        module        | the coupling module             | no  | coupling
        writePrecision| digits in the .dat file         | no  | 6
        stressScale   | physical over simulated stress  | no  | 1
        steadyState   | stop at steady state: from (s), window (s),
                        tolerance (relative); window 0 never stops | no |
    \endtable

SourceFiles
    suspensionStress.C

\*---------------------------------------------------------------------------*/

#ifndef functionObjects_suspensionStress_H
#define functionObjects_suspensionStress_H

#include "moduleFunctionObject.H"
#include "writeFile.H"
#include "vector.H"
#include "FixedList.H"
#include "DynamicList.H"

namespace Foam
{

class lbmDemCoupling;

namespace functionObjects
{

/*---------------------------------------------------------------------------*\
                         Class suspensionStress Declaration
\*---------------------------------------------------------------------------*/

class suspensionStress
:
    public moduleFunctionObject<lbmDemCoupling>,
    public writeFile
{
public:

    //- Stresses on one plate (Pa): fluid, contact, lubrication, total
    struct parts
    {
        FixedList<scalar, 4> tau;
        FixedList<scalar, 4> P;
    };


private:

    // Private Data

        //- Fluid wall index of the bottom and top plate
        FixedList<label, 2> walls_;

        //- Gap direction
        label gapDir_;

        //- The last evaluation
        FixedList<parts, 2> plates_;
        scalar gammaDot_, etaR_, muE_, Iv_;

        //- Physical over simulated stress (the Stokes-limit similarity)
        scalar stressScale_;

        //- Steady-state stop: samples of eta_r from time from_ on, the
        //  window (s) and the tolerance; window 0: never stops
        scalar steadyFrom_, steadyWindow_, steadyTolerance_;
        DynamicList<scalar> steadyTimes_, steadyEtaR_;
        bool steady_;


    // Private Member Functions

        //- Sample eta_r; stop the run at steady state: the means of eta_r
        //  over the last two windows differ by less than the tolerance
        void checkSteadyState();


public:

    //- Runtime type information
    TypeName("suspensionStress");


    // Constructors

        suspensionStress
        (
            const word& name,
            const Time& runTime,
            const dictionary& dict
        );


    //- Destructor
    virtual ~suspensionStress() = default;


    // Member Functions

        const FixedList<parts, 2>& plates() const { return plates_; }
        scalar etaR() const { return etaR_; }

        //- Whether the run stopped at steady state
        bool steady() const { return steady_; }

        virtual bool read(const dictionary& dict);
        virtual bool execute();
        virtual bool write();
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace functionObjects
} // End namespace Foam

#endif

// ************************************************************************* //
