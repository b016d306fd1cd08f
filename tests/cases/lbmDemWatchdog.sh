#!/bin/bash
#------------------------------------------------------------------------------
# The watchdog of a coupled run keeps the case usable: a dense shear cell
# (phi 0.58) with the slaved fluid's inertia lagged blows up; the watchdog
# stops it and writes the last state that passed every module's checks
# (fluid, particles, contacts, coupling of the same step) as a time
# directory, never over the start time's inputs (0/ unchanged, no state
# there). With the message's fix (slavedFluid implicit) the same case,
# rerun as it is, continues from that state past the step that failed.
#------------------------------------------------------------------------------
. "$LBMDEMFOAM_PROJECT_DIR/tests/cases/caseFunctions"

copyCase lbmDem/shearCell c
rm -rf c/0
setEntry c/system/shearCellDict phi 0.58
setEntry c/system/shearCellDict endStrain 0.15        # 319 lattice steps
setEntry c/system/shearCellDict averageFrom 0
addEntry c/system/shearCellDict writeVTK no
addEntry c/system/shearCellDict stabilityCheck off     # (plates as soft as the spheres: refused otherwise)
echo 'watchdog { snapshotInterval 50; }' >> c/constant/fluidProperties
echo 'slavedFluid lagged;' >> c/constant/couplingProperties
shearCellSetup -case c > c/log.shearCellSetup 2>&1 || fail "shearCellSetup failed"
createParticles -case c > c/log.createParticles 2>&1 || fail "createParticles failed"
before=$(cd c/0 && find . -type f -exec md5sum {} + | sort)

if runCase c
then
    fail "the lagged dense run was not stopped"
fi
log=c/log.lbmDemFoam
checkGrep $log "Watchdog: " "the watchdog stopped the run"
step=$(sed -n 's/.* at step \([0-9]*\) (t = .*/\1/p' $log | head -1)
[ -n "$step" ] || fail "the step is not named"
snap=$(sed -n 's/.*is written to "\(.*\)"$/\1/p' $log | head -1)
[ -n "$snap" ] || fail "no last good state written: $(grep -A4 FATAL $log)"
for f in fluid/state particles/state particles/contacts coupling/state uniform/time uniform/complete
do
    [ -f "$snap/$f" ] || fail "the last good state has no $f"
done
snapStep=$(foamDictionary "$snap/uniform/time" -entry index -value)
[ "$snapStep" -lt "$step" ] || fail "snapshot step $snapStep is not before the failure $step"
[ "$(cd c/0 && find . -type f -exec md5sum {} + | sort)" = "$before" ] \
    || fail "the start time's inputs changed"
note "ok: stopped at step $step, every module's state of step $snapStep written to ${snap##*/}, 0/ unchanged"

# The fix, and a rerun of the case as it is
sed -i 's/^slavedFluid lagged;$/slavedFluid implicit;/' c/constant/couplingProperties
mv $log c/log.first
runCase c || fail "the rerun with the fix failed: $(grep -A4 FATAL $log)"
# (from the snapshot, or from a regular write between it and the failure)
from=$(sed -n 's/.*initial state: read .*fluid\/state"\{0,1\} (step \([0-9]*\))$/\1/p' $log)
[ -n "$from" ] && [ "$from" -ge "$snapStep" ] && [ "$from" -lt "$step" ] \
    || fail "the rerun did not continue from a good state between steps $snapStep and $step (from '$from')"
last=$(foamDictionary "$(latestTime c | sed 's|^|c/|')/uniform/time" -entry index -value)
[ "$last" -gt "$step" ] || fail "the rerun stopped at step $last, before $step"
note "ok: rerun with slavedFluid implicit continued from step $from to step $last"
# The rerun started off the write schedule (which counts from the start
# time): its end is written all the same
end=$(foamDictionary c/constant/shearCellValues -entry endTime -value)
dt=$(foamDictionary "c/$(latestTime c)/uniform/time" -entry deltaT -value)
checkRange "$(latestTime c)" "$(awk -v e=$end -v d=$dt 'BEGIN { print e - 0.5*d }')" "$(awk -v e=$end -v d=$dt 'BEGIN { print e + 0.5*d }')" "the rerun's last time written (its end time)"
[ -f "c/$(latestTime c)/uniform/complete" ] || fail "the end time is not marked complete"

echo "PASS"
#------------------------------------------------------------------------------
