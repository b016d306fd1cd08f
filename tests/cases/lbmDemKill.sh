#!/bin/bash
#------------------------------------------------------------------------------
# Killed at a random moment (SIGKILL: after a random number of its writes
# and a random few milliseconds) while writing often, a coupled run
# continued with 'startFrom latestTime' ends bitwise where the uninterrupted
# run does: fluid populations, particles and contact history. A time
# directory the kill cut short is skipped (no uniform/complete). Trials:
# LBMDEMFOAM_KILL_TRIALS (default 3; tests/tools/killTrials runs 20).
#------------------------------------------------------------------------------
. "$LBMDEMFOAM_PROJECT_DIR/tests/cases/caseFunctions"

trials=${LBMDEMFOAM_KILL_TRIALS:-3}

smallShearCell base packed
setEntry base/system/controlDict writeControl timeStep
setEntry base/system/controlDict writeInterval 5
setEntry base/system/controlDict endTime 2.4e-4                 # 303 steps

cp -r base full
t0=$(date +%s.%N)
runCase full || fail "the uninterrupted run failed: $(grep -A3 FATAL full/log.lbmDemFoam)"
t1=$(date +%s.%N)
final=$(latestTime full)
runSeconds=$(awk "BEGIN { print $t1 - $t0 }")
note "uninterrupted: $runSeconds s to $final"

# The kill lands after a random number of the run's writes, and a random
# few milliseconds more: within the run however fast the machine is at the
# moment (a delay drawn from the uninterrupted run's time missed every run
# once the load on the machine fell between the two)
nWrites=$(ls -d full/[0-9]* | grep -vc '/0$')
[ "$nWrites" -gt 8 ] || fail "the uninterrupted run wrote $nWrites times, expected about 60"
RANDOM=12345
killed=0 skipped=0
for k in $(seq 1 $trials)
do
    c=trial$k
    rm -rf $c
    cp -r base $c
    after=$((2 + RANDOM % (nWrites - 6)))
    extra=$(awk "BEGIN { printf \"%.3f\", 0.02*$RANDOM/32767 }")
    (cd $c && exec lbmDemFoam > log.killed 2>&1) &
    pid=$!
    t0=$(date +%s.%N)
    while [ "$(ls -d $c/[0-9]* 2> /dev/null | grep -vc '/0$')" -lt "$after" ] \
       && [ -d /proc/$pid ] && ! grep -q '^End' $c/log.killed 2> /dev/null
    do
        sleep 0.002
    done
    sleep "$extra"
    kill -9 $pid 2> /dev/null
    wait $pid 2> /dev/null
    rc=$?
    delay=$(awk "BEGIN { print $(date +%s.%N) - $t0 }")
    [ $rc -eq 137 ] && killed=$((killed + 1))
    runCase $c || fail "$c: the continued run failed: $(grep -A3 FATAL $c/log.lbmDemFoam)"
    grep -q "is incomplete" $c/log.lbmDemFoam && skipped=$((skipped + 1))
    for f in fluid/state particles/state particles/contacts
    do
        cmp -s "full/$final/$f" "$c/$final/$f" \
            || fail "$c (killed after $delay s): $f at $final differs from the uninterrupted run"
    done
    from=$(sed -n 's/.*initial state: read .*fluid\/state"\{0,1\} (step \([0-9]*\))$/\1/p' $c/log.lbmDemFoam)
    note "ok: $c killed after $(printf %.2f $delay) s (write $after + $extra s; exit $rc), continued from step ${from:-0}, bitwise equal at the end"
    rm -rf $c
done
note "ok: $trials trials ($killed killed while running, $skipped continued past an incomplete time directory)"
[ $killed -gt 0 ] || fail "no trial was killed while running"

echo "PASS"
#------------------------------------------------------------------------------
