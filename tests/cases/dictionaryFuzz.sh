#!/bin/bash
#------------------------------------------------------------------------------
# A fixed subset of the dictionary fuzz (tests/tools/fuzzDictionaries): 80
# mutations of the coupled shear cell's dictionaries (all three modules,
# the function objects, the set-up and the packing), seed 17. Every run
# ends in exit 0 or in a FatalError that names the mutated file; no signal,
# no run beyond 60 s.
#------------------------------------------------------------------------------
. "$LBMDEMFOAM_PROJECT_DIR/tests/cases/caseFunctions"

"$LBMDEMFOAM_PROJECT_DIR/tests/tools/fuzzDictionaries" -n 80 -seed 17 -dir fuzz > log.fuzz 2>&1
status=$?
grep "^FAIL" log.fuzz | head -20 | sed 's/^/    /'
last=$(tail -1 log.fuzz)
[ $status -eq 0 ] || fail "fuzz: $last"
note "ok: $last"

# Two mutations that once ended in a signal: a list read as its size
# (periodic -1: OpenFOAM's List reader aborts) and a step count beyond a
# label (endTime 1e300: a floating-point exception)
smallShearCell base packed
for m in "constant/boxProperties periodic -1" "system/controlDict endTime 1e300"
do
    set -- $m
    rm -rf c
    cp -r base c
    sed -i -E "s/^([[:space:]]*$2[[:space:]]+)[^;]*;/\\1$3;/" c/$1
    grep -qE "^[[:space:]]*$2[[:space:]]+$3;" c/$1 || fail "could not set $2 $3 in $1"
    timeout 60 lbmDemFoam -case c > c/log 2>&1
    status=$?
    [ $status -eq 1 ] || fail "$2 $3: exit $status, not a FatalError"
    sed -n '/FOAM FATAL/,$p' c/log | grep -q "${1##*/}" \
        || fail "$2 $3: the message does not name ${1##*/}: $(sed -n '/FOAM FATAL/,+4p' c/log)"
    note "ok: $2 $3 refused: $(sed -n '/FOAM FATAL/{n;p}' c/log | cut -c1-100)"
done

echo "PASS"
#------------------------------------------------------------------------------
