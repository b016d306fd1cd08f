#!/bin/bash
#------------------------------------------------------------------------------
# Nothing is lost on an interrupt: SIGINT (Ctrl-C) or SIGTERM makes the host
# write the current state and stop cleanly; the run continues from it.
#------------------------------------------------------------------------------
. "$LBMDEMFOAM_PROJECT_DIR/tests/cases/caseFunctions"

copyCase lbm/couette c
setEntry c/system/controlDict endTime 100           # far beyond reach
setEntry c/system/controlDict writeInterval 100

for sig in INT TERM
do
    rm -rf c/[0-9]* c/postProcessing c/VTK
    lbmDemFoam -case c > c/log.$sig 2>&1 &
    pid=$!
    sleep 3
    kill -$sig $pid
    wait $pid
    status=$?
    [ "$status" -eq 0 ] || fail "SIG$sig: exit status $status, expected 0"
    checkGrep c/log.$sig "caught: writing the current state and stopping" "SIG$sig caught"
    t=$(latestTime c)
    [ -n "$t" ] && [ -f "c/$t/fluid/state" ] || fail "SIG$sig: no state written"
    note "ok: SIG$sig wrote the state at t = $t"
done

# Continue from it for a few steps
setEntry c/system/controlDict startFrom latestTime
setEntry c/system/controlDict endTime "$(awk -v t=$t 'BEGIN { printf "%.10g", t + 1e-4 }')"
runCase c || fail "restart after the interrupt failed"
checkGrep c/log.lbmDemFoam "initial state: read .*$t/fluid/state" "restart read the interrupted state"

echo "PASS"
#------------------------------------------------------------------------------
