#!/bin/bash
#------------------------------------------------------------------------------
# A run split by a 'startFrom latestTime' restart ends bitwise identical to
# the unsplit run, restarting after an odd and after an even step count
# (the two halves of the AA pattern), with a moving wall and a body force.
#------------------------------------------------------------------------------
. "$LBMDEMFOAM_PROJECT_DIR/tests/cases/caseFunctions"

copyCase lbm/couette full
setEntry full/constant/fluidProperties acceleration "(50 0 0)"
setEntry full/constant/fluidProperties collision TRT
setEntry full/system/controlDict writeControl timeStep
setEntry full/system/controlDict writeInterval 101
setEntry full/system/controlDict endTime 0.000172     # 304 steps
setEntry full/system/controlDict functions/wallStress/writeInterval 10
runCase full || fail "unsplit run failed"

times=($(foamListTimes -case full -noZero))
[ "${#times[@]}" -ge 3 ] || fail "expected 3 written times, found ${times[*]}"
note "written times: ${times[*]} (steps 101, 202, 303)"
final=${times[2]}

for k in 0 1
do
    split="split$k"
    mkdir -p "$split"
    cp -r full/system full/constant "$split"/
    cp -r "full/${times[$k]}" "$split"/
    setEntry "$split/system/controlDict" startFrom latestTime
    runCase "$split" || fail "$split run failed: $(tail -5 "$split/log.lbmDemFoam")"
    checkGrep "$split/log.lbmDemFoam" "initial state: read .*${times[$k]}/fluid/state" \
        "$split restarted from ${times[$k]}"
    [ -f "$split/$final/fluid/state" ] || fail "$split wrote no state at $final"
    cmp "full/$final/fluid/state" "$split/$final/fluid/state" \
        || fail "$split: state at $final differs from the unsplit run"
    note "ok: $split state at $final is bitwise identical to the unsplit run"

    # The wall stress time series of the second half matches line by line
    awk -v t0="${times[$k]}" '!/^#/ && $1 + 0 > t0 + 0' full/postProcessing/wallStress/0/wallStress.dat > a.dat
    cat "$split/postProcessing/wallStress/${times[$k]}/wallStress.dat" | grep -v '^#' > b.dat
    [ -s b.dat ] || fail "$split wrote no wall stress"
    cmp a.dat b.dat || fail "$split: wall stress series differs from the unsplit run"
    note "ok: $split wall stress series identical ($(wc -l < b.dat) lines)"
done

echo "PASS"
#------------------------------------------------------------------------------
