#!/bin/bash
#------------------------------------------------------------------------------
# The coupled shear cell split by a 'startFrom latestTime' restart (after an
# odd and after an even number of lattice steps) ends bitwise identical to
# the unsplit run: fluid populations, particles and contact history; and
# its relative viscosity is in the range of the dense-suspension laws. One
# thread gives the same result as several.
#------------------------------------------------------------------------------
. "$LBMDEMFOAM_PROJECT_DIR/tests/cases/caseFunctions"

copyCase lbmDem/shearCell full
shearCellSetup -case full > full/log.shearCellSetup 2>&1 || fail "shearCellSetup failed"
setEntry full/system/controlDict startFrom startTime
setEntry full/system/controlDict writeControl timeStep
setEntry full/system/controlDict writeInterval 41
setEntry full/system/controlDict endTime 5.5e-5          # 123 steps
setEntry full/constant/fluidProperties writeVTK no
setEntry full/constant/particlesProperties writeVTK no
createParticles -case full > full/log.createParticles 2>&1 || fail "createParticles failed"
runCase full || fail "unsplit run failed: $(grep -A3 FATAL full/log.lbmDemFoam)"

times=($(foamListTimes -case full -noZero))
[ "${#times[@]}" -ge 3 ] || fail "expected 3 written times, found ${times[*]}"
final=${times[2]}
note "written times: ${times[*]} (steps 41, 82, 123)"

for k in 0 1
do
    split="split$k"
    mkdir -p "$split"
    cp -r full/system full/constant full/0 "$split"/
    cp -r "full/${times[$k]}" "$split"/
    setEntry "$split/system/controlDict" startFrom latestTime
    runCase "$split" || fail "$split failed: $(grep -A3 FATAL $split/log.lbmDemFoam)"
    for f in fluid/state particles/state particles/contacts
    do
        cmp -s "full/$final/$f" "$split/$final/$f" \
            || fail "$split: $f at $final differs from the unsplit run"
    done
    note "ok: $split (restart at ${times[$k]}) ends bitwise identical: fluid, particles, contacts"
done

# The same run on one thread: the same populations, particles and contacts
# (the coupling sums every cell and sphere in a fixed order; only the wall
# force sums of the fluid's boundary pass are reductions)
mkdir -p serial
cp -r full/system full/constant full/0 serial/
OMP_NUM_THREADS=1 runCase serial || fail "one-thread run failed"
from() { tail -c +"$(grep -abo '^populations' "$1" | head -1 | cut -d: -f1)" "$1"; }
cmp -s <(from "full/$final/fluid/state") <(from "serial/$final/fluid/state") \
    || fail "populations on one thread differ from two"
for f in particles/state particles/contacts
do
    cmp -s "full/$final/$f" "serial/$final/$f" || fail "$f on one thread differs from two"
done
note "ok: one thread gives the same populations, particles and contacts as $(nproc)"

# A longer run: eta_r at phi = 0.3 between Krieger-Dougherty (2.75) and
# Boyer et al. (3.31), each +-25 % (the microstructure needs strain ~1)
copyCase lbmDem/shearCell long
shearCellSetup -case long > long/log.shearCellSetup 2>&1 || fail "shearCellSetup failed"
setEntry long/system/controlDict startFrom startTime
setEntry long/system/controlDict endTime 0.0019         # strain 2
setEntry long/constant/fluidProperties writeVTK no
setEntry long/constant/particlesProperties writeVTK no
createParticles -case long > long/log.createParticles 2>&1 || fail "createParticles failed"
runCase long || fail "long run failed"
eta=$(suspensionScaling -series long/postProcessing/stress/0/stress.dat -column 18 -from 0.00095 | awk '{ print $2 }')
checkRange "$eta" 2.06 4.14 "eta_r at phi = 0.3, strain 1-2"

echo "PASS"
#------------------------------------------------------------------------------
