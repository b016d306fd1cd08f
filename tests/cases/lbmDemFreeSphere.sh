#!/bin/bash
#------------------------------------------------------------------------------
# A free, neutrally buoyant sphere at mid-gap of plane Couette flow spins up
# to omega = gammadot/2 within 2 % and stays at mid-gap.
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

checkGrep c/log.lbmDemFoam "^Project libraries loaded: \(.*libDEM.so.*libLBM.so.*libLBMDEM.so" \
    "the coupled case loads fluid, particles and coupling"

echo "PASS"
#------------------------------------------------------------------------------
