#!/bin/bash
#------------------------------------------------------------------------------
# lbmDemFoam -postProcess re-runs the function objects on written times from
# the saved module state, without a mesh: the profile of the latest time is
# reproduced exactly, the wall stress of each selected time is written to a
# new file (the run's own output is left as it was).
#------------------------------------------------------------------------------
. "$LBMDEMFOAM_PROJECT_DIR/tests/cases/caseFunctions"

copyCase lbm/couette c
setEntry c/constant/boxProperties L "(1e-5 1e-5 1.6e-4)"
setEntry c/system/controlDict endTime 0.008
setEntry c/system/controlDict writeInterval 0.004
runCase c || fail "run failed"

t=$(latestTime c)
cp "c/postProcessing/profile/$t/profile.dat" profile.run
md5sum c/postProcessing/wallStress/0/wallStress.dat > stress.md5

lbmDemFoam -case c -postProcess -latestTime > c/log.postProcess 2>&1 \
    || fail "-postProcess -latestTime failed: $(tail -5 c/log.postProcess)"
checkGrep c/log.postProcess "^Time = $t" "post-processed time $t"
cmp -s profile.run "c/postProcessing/profile/$t/profile.dat" \
    || fail "post-processed profile differs from the run's"
note "ok: profile at $t reproduced exactly"
md5sum -c --quiet stress.md5 || fail "the run's wallStress.dat was modified"
note "ok: the run's wallStress.dat untouched"

pp=$(ls c/postProcessing/wallStress/0/wallStress_*.dat 2>/dev/null | head -1)
[ -n "$pp" ] || fail "no post-processed wall stress file"
err=$(grep -v '^#' "$pp" | tail -1 | awk '{ ex = 0.0206*0.1/1.6e-4; a = ($2 - ex)/ex; if (a < 0) a = -a; printf "%.3e", a }')
checkLess "$err" 1e-10 "post-processed wall stress error"

# All times: one line per written time
lbmDemFoam -case c -postProcess -noZero > c/log.postProcessAll 2>&1 \
    || fail "-postProcess (all times) failed"
n=$(grep -c "^Time = " c/log.postProcessAll)
[ "$n" -eq 2 ] || fail "expected 2 post-processed times, got $n"
note "ok: 2 times post-processed"

echo "PASS"
#------------------------------------------------------------------------------
