/*---------------------------------------------------------------------------*\
  lbmDemFoam: coupled lattice-Boltzmann / discrete-element suspensions
  License: GPL-3.0-or-later
-------------------------------------------------------------------------------
Class
    Foam::shearCellPoint

Description
    One point of the shear-cell study, defined by its physical parameters
    (system/shearCellDict), and what follows from them:
    - the dimensionless groups: the particle Reynolds number
      Re_p = rho gammadot D^2/eta_f (the Stokes number, for neutrally
      buoyant particles), the stiffness number kappa = k_n/(eta_f gammadot
      D) and the cost in lattice steps per unit strain,
      3 n^2/((tau - 1/2) Re_p) for n cells per diameter;
    - the lattice: the cell dx = D/n and the largest relaxation time tau
      (the largest time step) that keeps the plates' lattice Mach number
      within MaMax, bounded by [tauMin, tauMax]; a point for which no tau
      in that range keeps Ma <= MaMax is refused, with what would make it
      possible;
    - the Stokes-limit similarity, if asked for: when Re_p is below the
      simulated Re_sim, inertia is negligible and the point is run with the
      fluid viscosity and the contact stiffness both lowered by
      s = Re_p/Re_sim (kappa kept, the cost divided by s), the stresses
      mapped back by 1/s; points denser than its phiMax (default 0.55,
      where it was measured to hold) run directly;
    - the run: end time and averaging window from strains.

    The stiffness scales with the diameter: k_n = k_n,ref (D/D_ref)^p
    (p = 1 keeps the overlap per diameter at a given stress).

SourceFiles
    shearCellPoint.C

\*---------------------------------------------------------------------------*/

#ifndef shearCellPoint_H
#define shearCellPoint_H

#include "dictionary.H"
#include "vector.H"

namespace Foam
{

/*---------------------------------------------------------------------------*\
                        Class shearCellPoint Declaration
\*---------------------------------------------------------------------------*/

class shearCellPoint
{
public:

    // Public Data: the physical point (SI)

        scalar Dmax, alpha, rho, mu, phi;
        label seed;
        scalar knRef, Dref, knExponent, restitution, muP;
        scalar wallKnFactor;        //!< plates' stiffness over kn
        scalar wallMu;              //!< plates' contact friction
        scalar wallRollingFriction; //!< plates' rolling resistance
        scalar gammaDot;
        vector box;                 //!< box lengths in Dmax
        scalar cellsPerDiameter;
        scalar endStrain, averageFrom;
        scalar steadyWindow, steadyTolerance;   //!< window 0: no early stop
        scalar MaMax, tauMin, tauMax;
        scalar contactSteps;        //!< smallest t_c in lattice steps
        scalar ReSim;               //!< 0: no similarity
        scalar similarityPhiMax;    //!< denser points are not mapped
        bool writeVTK;              //!< VTK output of the modules
        bool stabilityCheck;        //!< refuse beyond the measured limits


    // Public Data: derived

        scalar kn;                  //!< physical stiffness at Dmax (N/m)
        scalar Rep, kappa;
        scalar s;                   //!< similarity factor (1: none)
        scalar muSim, knSim;        //!< as simulated
        scalar dx, tau, Ma, dt, U;
        scalar stepsPerStrain;
        label cells[3];
        scalar contactTime, demStep;
        label subSteps;
        string tauNote;             //!< why tau is below its range's top


    // Measured limits (base group, see doc/stability.md)

        //- Densest frictional solid fraction measured (phi 0.60 ran to
        //  strain 3 with and without lubrication with the contact time
        //  5.8 lattice steps); denser points are refused
        static constexpr scalar maxMeasuredPhi = 0.60;

        //- Largest Re/n, the simulated particle Reynolds number over the
        //  cells per diameter (the Reynolds number of the flow about the
        //  particles on one cell): measured at D_p 8.931 mm in 2.06 Pa s,
        //  phi 0.1-0.46, 8-12 cells per D_p: at phi 0.1 the block error of
        //  eta_r is 0.3-0.4 % up to 2.7, 2-4 % at 3.0-3.4; from 3.6 eta_r
        //  is wrong or the fluid runs away (doc/stability.md)
        static constexpr scalar maxCellReynolds = 2.8;

        //- From this frictional solid fraction the lattice step is at most
        //  t_c/jammedContactSteps: at phi 0.57-0.60 the fluid's density at
        //  the spheres' contacts strayed by up to 0.20-0.33 with t_c 1.2
        //  lattice steps (tau 0.8; the watchdog stops at 0.2), at 330 and
        //  100 1/s as at 1056, and by 0.13-0.18 with 5.8. Friction
        //  above highFriction jams looser packings: with mu_p 1.0 phi 0.55
        //  was stopped by the density at the contacts at tau 0.8 at 100,
        //  330 and 1056 1/s (phi 0.54 ran), so there it is
        //  jammedPhiHighFriction; so it is with plates that grip (rolling
        //  resistance on their contacts): phi 0.55 with mu_p 0.5 was
        //  stopped by the density at 33 and 100 1/s at tau 0.8
        static constexpr scalar jammedPhi = 0.56;
        static constexpr scalar highFriction = 0.5;
        static constexpr scalar jammedPhiHighFriction = 0.55;
        static constexpr scalar jammedContactSteps = 5.8;

        //- Both (friction above highFriction and plates that grip) jam
        //  looser still: mu_p 1.0 at phi 0.54 between plates that grip
        //  was stopped by the density at the contacts at tau 0.8 at 33,
        //  100 and 330 1/s (phi 0.52 ran at all four rates)
        static constexpr scalar jammedPhiHighFrictionGrip = 0.54;

        //- With plates that grip, from gripJammedPhi the lattice step is at
        //  most t_c/gripContactSteps: at phi 0.59 at 100 1/s (6 D_p box,
        //  seed 1) t_c in 5.8 steps was stopped at strain 0.6 by the
        //  density at a contact (0.83-1.22 rho0, lattice Mach 0.13), and
        //  phi 0.60 at 1056 1/s at strain 1.6 by an overlap of 0.2 D; with
        //  10 both ran to strain 3 (largest overlap 0.13 and 0.16 D, no
        //  density excursion beyond 0.2), and phi 0.59 at 330 and 0.60 at
        //  100 1/s ran with either (eta_r within 11 % and 1.3 %)
        static constexpr scalar gripJammedPhi = 0.59;
        static constexpr scalar gripContactSteps = 10;

        //- From this solid fraction the chosen tau is at most denseTauMax
        //  (at tau 1.0 in a 6 D_p box phi 0.55 failed at strain 0.78 and
        //  0.58 at 0.6; at tau 0.8 phi 0.55 ran to strain 1 and 0.58 to
        //  1.5 in an 8 D_p box)
        static constexpr scalar densePhi = 0.5;
        static constexpr scalar denseTauMax = 0.8;

        //- Frictional from jammedPhi with soft contacts (kappa in
        //  [softKappaMin, softKappa)) the chosen tau is at most
        //  softTauMax: at phi 0.60 (6 D_p box) kappa 6.8e4 at tau
        //  0.595-0.69 was stopped at strain 1.35-1.66 by the density at
        //  the plates (beyond 0.3), with t_c resolved in 5.8 or 10 lattice
        //  steps; at tau 0.55 and 0.53 it ran without an excursion beyond
        //  0.2, and so did five points of kappa 6.5e4-6.8e4 at 0.55;
        //  kappa 2.1e5 ran at tau up to 0.609; kappa 6.5e3 ran at tau 0.8
        //  and was stopped at 0.55 (an overlap of 0.2 D)
        //  (Below softKappaMin from inertialJammedPhi a warning: at
        //  phi 0.59-0.60 kappa 6.5e3 and 2.1e4 ran in some boxes and
        //  tau and were stopped in others; from 6.8e4 all ran in an 8
        //  D_p box)
        static constexpr scalar softKappaMin = 3.5e4;
        static constexpr scalar softKappa = 1.5e5;
        static constexpr scalar softTauMax = 0.55;

        //- Frictional from edgePhi with kappa in [softKappaMin, softKappa)
        //  a warning too: at phi 0.60 in the 8 D_p box to strain 4 (the
        //  groups' design, tau 0.55), kappa 6.8e4 ran in 2 of 3 points
        //  and was stopped by an overlap of 0.2 D at strain 3.3 in the
        //  third (eta_r/kappa 0.015 where it ran); kappa 2.1e5 ran in 3
        //  of 3. At phi 0.59 kappa 6.8e4 ran in 3 of 3
        static constexpr scalar edgePhi = 0.595;
        static constexpr scalar edgeKappa = 2.1e5;

        //- Frictional from inertialJammedPhi, Re_sim above
        //  maxJammedReynolds is refused: measured at D_p 8.931 mm in 2.06
        //  Pa s (6 D_p box, plates that grip, k_n 0.25-4 times the
        //  study's, 1-3 packings), phi 0.59-0.60 ran at Re_p 4.5 and 7.4
        //  (19 of 24 points, 8 of 8 at 7.4) and stopped at 9.9 (7 of 8)
        //  and 14.9 (12 of 12, at every stiffness, 10 cells per D_p
        //  included), by an overlap of 0.2 D or the fluid's density
        static constexpr scalar inertialJammedPhi = 0.59;
        static constexpr scalar maxJammedReynolds = 8.5;

        //- Frictional from inertialJammedPhi, a collision number
        //  sqrt(Re_sim/kappa) above softCollisions is warned of: the
        //  largest overlap over D is 0.24-0.34, 0.9-1.2, 1.8-3.0 and
        //  3.5-5.3 times it at phi 0.1, 0.3, 0.46 and 0.5 (Re_p 4.5-15,
        //  kappa 5e3-3e5); at phi 0.59-0.60 and Re_p 4.5-7.4 the points
        //  ran up to 0.0134 (but two, stopped by the fluid's density) and
        //  3 of 4 stopped at 0.0162 (an overlap of 0.2 D)
        static constexpr scalar softCollisions = 0.015;


private:

    // Private Member Functions

        void read(const dictionary& dict);
        void chooseLattice(const dictionary& dict);

        //- Refuse a point denser than measured stable (stabilityCheck)
        void checkStability(const dictionary& dict) const;

        //- Refuse the point for entry key of dict, naming why, or with
        //  stabilityCheck off warn and run it as asked
        void refuse
        (
            const dictionary& dict,
            const word& key,
            const std::string& why
        ) const;
        void demSteps();

        //- Contact time of the stiffest contact (s): a pair of the
        //  smallest spheres, or one of them on a plate
        scalar stiffestContactTime() const;

        //- The largest tau whose lattice step is t_c/contactSteps
        //  (GREAT: no such limit)
        scalar tauForContacts() const;


public:

    // Constructors

        //- Read the point and derive the rest; input errors name the entry
        explicit shearCellPoint(const dictionary& dict);


    // Member Functions

        //- The box (m)
        vector L() const { return Dmax*box; }

        //- The gap between the plates (m)
        scalar H() const { return Dmax*box.z(); }

        scalar endTime() const { return endStrain/gammaDot; }

        //- The particle Reynolds number simulated: Re_sim where the
        //  similarity maps the point, Re_p otherwise
        scalar ReSimulated() const { return s < 1 ? ReSim : Rep; }

        //- sqrt(Re_sim/kappa), the collisions' overlap scale over D: a
        //  collision at gammadot D overlaps by about this (the largest
        //  overlap at phi 0.3 is about once it, 4 times at 0.5)
        scalar collisionNumber() const { return std::sqrt(ReSimulated()/kappa); }

        //- How the log names the collision number
        const char* collisionName() const
        {
            return s < 1 ? "sqrt(Re_sim/kappa)" : "sqrt(Re_p/kappa)";
        }

        //- The plates' contacts have rolling resistance: they grip
        bool platesGrip() const { return wallRollingFriction > 0; }

        //- Lattice steps between the samples of the particles' measures
        //  (clusters, bulk shear rate, coordination): 50, or fewer where
        //  the averaging window would hold fewer than 40 samples (the
        //  block average needs 20; an inertial point runs 400 lattice
        //  steps per unit strain)
        label sampleInterval() const
        {
            const scalar windowSteps =
                (endStrain - averageFrom)*stepsPerStrain;
            return max(label(1), min(label(50), label(windowSteps/40)));
        }

        //- The solid fraction from which this point's friction jams
        scalar jammedPhiOf() const
        {
            if (muP > highFriction && platesGrip())
            {
                return jammedPhiHighFrictionGrip;
            }
            return muP > highFriction || platesGrip()
              ? jammedPhiHighFriction : jammedPhi;
        }

        //- Frictional and at least jammedPhiOf(): the lattice step
        //  resolves the contacts (jammedContactSteps)
        bool jammed() const { return muP > 0 && phi >= jammedPhiOf(); }

        //- Jammed between plates that grip from gripJammedPhi on: the
        //  lattice step is at most t_c/gripContactSteps
        bool gripJammed() const
        {
            return
                jammed() && platesGrip()
             && phi >= gripJammedPhi - 1e-9;
        }

        //- The default contactSteps: jammedContactSteps when jammed,
        //  gripContactSteps when gripJammed
        scalar defaultContactSteps() const
        {
            if (!jammed())
            {
                return 0;
            }
            return gripJammed() ? gripContactSteps : jammedContactSteps;
        }

        //- Jammed with contacts soft enough to need tau <= softTauMax
        bool softJammed() const
        {
            return jammed() && kappa >= softKappaMin && kappa < softKappa;
        }

        //- Lattice Mach number of plates moving at +-U, at tau
        scalar MachAt(const scalar tau) const;

        //- A tau given beyond a measured limit (why: the message): refused
        //  with the tau that works, or only warned with stabilityCheck off
        void refuseTau
        (
            const dictionary& latticeDict,
            const std::string& why,
            const scalar tauThatWorks
        ) const;

        //- Write the derived values as the entries of a dictionary
        void writeValues(Ostream& os) const;

        //- Describe the point: groups, lattice, DEM, cost
        void print(Ostream& os) const;
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace Foam

#endif

// ************************************************************************* //
