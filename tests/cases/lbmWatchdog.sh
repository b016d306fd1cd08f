#!/bin/bash
#------------------------------------------------------------------------------
# Stability at the extremes:
# - inside the envelope at its edges (tau = 0.506 with Ma = 0.29) Couette
#   flow runs and stays exact (to 1e-9 at this extreme);
# - an impulsively started cavity at Ma = 0.3 with BGK near tau = 1/2 blows
#   up: the watchdog stops it, names the cell and step, and writes the last
#   state that passed its check as a time directory; restarting from it
#   reproduces the failure at the same step (the state is exact);
# - a non-finite initial state is refused before the first step.
#------------------------------------------------------------------------------
. "$LBMDEMFOAM_PROJECT_DIR/tests/cases/caseFunctions"

# Edge of the envelope: tau 0.506 and Ma 0.29 together (Re 1360)
copyCase lbm/couette edge
setEntry edge/constant/fluidProperties tau 0.506
setEntry edge/constant/boxProperties walls/top/U "(150 0 0)"
setEntry edge/constant/boxProperties L "(1e-5 1e-5 1.6e-4)"
setEntry edge/constant/fluidProperties writeVTK no
setEntry edge/system/controlDict endTime 0.006
setEntry edge/system/controlDict writeInterval 0.006
runCase edge || fail "Couette at tau 0.506, Ma 0.29 failed: $(grep -A3 'FATAL' edge/log.lbmDemFoam)"
checkGrep edge/log.lbmDemFoam "Ma = 0.29" "Couette ran at Ma 0.29"
t=$(latestTime edge)
err=$(awk '!/^#/ { e = ($2 - 150*$1/1.6e-4)/150; if (e < 0) e = -e; if (e > m) m = e } END { printf "%.3e", m }' \
    edge/postProcessing/profile/$t/profile.dat)
checkLess "$err" 1e-10 "Couette at tau 0.506, Ma 0.29: profile error"
err=$(tail -1 edge/postProcessing/wallStress/0/wallStress.dat | awk '{ ex = 0.0206*150/1.6e-4; a = ($2 - ex)/ex; b = (-$6 - ex)/ex; if (a < 0) a = -a; if (b < 0) b = -b; printf "%.3e", (a > b ? a : b) }')
checkLess "$err" 1e-9 "Couette at tau 0.506, Ma 0.29: wall stress error"

# A cavity that blows up
copyCase lbm/couette cavity
p=cavity/constant/fluidProperties
setEntry $p collision BGK
removeEntry $p tau
foamDictionary $p -entry Ma -add 0.3 > /dev/null
setEntry cavity/constant/boxProperties L "(3.2e-4 3.2e-4 3.2e-4)"
setEntry cavity/constant/boxProperties periodic "()"
setEntry cavity/constant/boxProperties walls "{ xlo { face xMin; } xhi { face xMax; } ylo { face yMin; } yhi { face yMax; } bottom { face zMin; } top { face zMax; U (30 0 0); } }"
setEntry $p writeVTK no
foamDictionary $p -entry watchdog -add "{ snapshotInterval 4; }" > /dev/null
removeEntry cavity/system/controlDict functions
setEntry cavity/system/controlDict endTime 1e-4

if runCase cavity
then
    fail "the unstable cavity was not stopped"
fi
log=cavity/log.lbmDemFoam
checkGrep $log "Watchdog: density excursion" "watchdog stopped the cavity"
checkGrep $log "at cell \([0-9]+ [0-9]+ [0-9]+\) \(centre" "the cell is named"
step=$(sed -n 's/.* at step \([0-9]*\) (t = .*/\1/p' $log | head -1)
[ -n "$step" ] || fail "the step is not named"
note "ok: failed at step $step"
snap=$(sed -n 's/.*is written to "\(.*\)"$/\1/p' $log | head -1)
[ -n "$snap" ] && [ -f "$snap/fluid/state" ] && [ -f "$snap/uniform/time" ] \
    || fail "no last good state written ($snap)"
snapStep=$(foamDictionary "$snap/uniform/time" -entry index -value)
[ "$snapStep" -lt "$step" ] || fail "snapshot step $snapStep is not before the failure $step"
note "ok: last good state at step $snapStep written to ${snap##*/}"

# Restart from it: the same failure at the same step
setEntry cavity/system/controlDict startFrom latestTime
mv $log cavity/log.first
if runCase cavity
then
    fail "the restarted cavity was not stopped"
fi
checkGrep $log "initial state: read .*fluid/state\"? \(step $snapStep\)" "restart read the snapshot"
step2=$(sed -n 's/.* at step \([0-9]*\) (t = .*/\1/p' $log | head -1)
[ "$step2" = "$step" ] || fail "restarted run failed at step $step2, not $step"
diff <(grep "Watchdog:" cavity/log.first) <(grep "Watchdog:" $log) > /dev/null \
    || fail "restarted failure message differs"
note "ok: restart reproduces the failure at step $step"

# A state with a NaN is refused at the start
copyCase lbm/couette nan
setEntry nan/system/controlDict endTime 2e-5
setEntry nan/system/controlDict writeInterval 1e-5
runCase nan || fail "nan: the first run failed"
t=$(latestTime nan)
rm -rf nan/postProcessing
size=$(stat -c %s "nan/$t/fluid/state")
printf '\x00\x00\x00\x00\x00\x00\xf8\x7f%.0s' 1 2 3 4 5 6 7 8 | \
    dd of="nan/$t/fluid/state" bs=1 seek=$((size/2 / 8 * 8)) conv=notrunc 2> /dev/null
setEntry nan/system/controlDict startFrom latestTime
# With its checksum the block is refused as damaged
if runCase nan
then
    fail "a state with NaN was not refused"
fi
checkGrep nan/log.lbmDemFoam "Entry 'populations' is damaged" "NaN in a checksummed state refused as damaged"
# Without checksums (as files written before them, which are read
# unchecked) the density check refuses it
perl -0pi -e 's/\) h[0-9a-f]{16};/);/g' "nan/$t/fluid/state"
if runCase nan
then
    fail "a state with NaN and no checksum was not refused"
fi
checkGrep nan/log.lbmDemFoam "initial state has a non-positive, non-finite or out-of-range density at cell" \
    "NaN initial state refused"
checkGrep nan/log.lbmDemFoam "fluidProperties" "the file is named"

echo "PASS"
#------------------------------------------------------------------------------
