#!/bin/bash
#------------------------------------------------------------------------------
# A free, neutrally buoyant sphere at mid-gap of plane Couette flow spins up
# to omega = gammadot/2 within 2 % and stays at mid-gap; -postProcess of the
# coupled case runs and does not pretend to measure hydrodynamic forces.
#------------------------------------------------------------------------------
. "$LBMDEMFOAM_PROJECT_DIR/tests/cases/caseFunctions"

copyCase lbmDem/freeSphereShear c
cp "$tutorials/lbmDem/freeSphereShear/compareSpin" .
setEntry c/system/controlDict endTime 0.0015         # strain 1.1
setEntry c/system/controlDict writeInterval 0.0015
runCase c || fail "run failed: $(grep -A3 FATAL c/log.lbmDemFoam)"

read ratio drift < <(./compareSpin c | awk '{ print $3, ($5 < 0 ? -$5 : $5) }')
checkRange "$ratio" 0.98 1.02 "omega_y/(gammadot/2)"
checkLess "$drift" 1e-3 "|drift|/H from mid-gap"

# -postProcess cannot measure hydrodynamic forces (no step is taken): it
# says so and leaves the run's series as it was
cp c/postProcessing/forces/0/forces.dat forces.before
lbmDemFoam -case c -postProcess -latestTime > log.postProcess 2>&1 || fail "-postProcess failed"
checkGrep log.postProcess "hydrodynamic forces are measured during the run only" \
    "-postProcess warns that it cannot measure hydrodynamic forces"
cmp -s forces.before c/postProcessing/forces/0/forces.dat || fail "-postProcess changed the run's forces.dat"
[ "$(ls c/postProcessing/forces/0)" = "forces.dat" ] || fail "-postProcess wrote forces: $(ls c/postProcessing/forces/0)"

checkGrep c/log.lbmDemFoam "^Project libraries loaded: \(.*libDEM.so.*libLBM.so.*libLBMDEM.so" \
    "the coupled case loads fluid, particles and coupling"

echo "PASS"
#------------------------------------------------------------------------------
