#!/bin/bash
#------------------------------------------------------------------------------
# Damaged restart files are refused with the file named, never with a
# signal or a silent wrong start: each of the files a coupled restart reads
# (fluid state, particle state, contact history, coupling state,
# uniform/time, and 0/particles/initial for a fresh start), truncated to
# half and with bytes overwritten in its middle. The undamaged copy
# restarts.
#------------------------------------------------------------------------------
. "$LBMDEMFOAM_PROJECT_DIR/tests/cases/caseFunctions"

smallShearCell base packed
setEntry base/system/controlDict writeControl timeStep
setEntry base/system/controlDict writeInterval 20
setEntry base/system/controlDict endTime 3.2e-5                # 40 steps
runCase base || fail "the run failed: $(grep -A3 FATAL base/log.lbmDemFoam)"
last=$(latestTime base)
setEntry base/system/controlDict endTime 4.8e-5                # 20 more

# The undamaged copy continues
cp -r base ok
runCase ok || fail "the undamaged restart failed: $(grep -A3 FATAL ok/log.lbmDemFoam)"

n=0
for f in $last/fluid/state $last/particles/state $last/particles/contacts \
         $last/coupling/state $last/uniform/time 0/particles/initial
do
    for damage in truncated overwritten
    do
        rm -rf c
        cp -r base c
        # a fresh start reads 0/particles/initial
        [ "$f" = 0/particles/initial ] && rm -rf $(ls -d c/[1-9]* c/0.* 2>/dev/null)
        size=$(stat -c %s "c/$f")
        if [ $damage = truncated ]
        then
            truncate -s $((size/2)) "c/$f"
        else
            # in the middle of what follows the header (not in a comment)
            start=$(grep -a -b -m1 '^// \* \*' "c/$f" | cut -d: -f1)
            start=${start:-0}
            printf 'XXXXXXXXXXXXXXXXXXXXXXXXXXXXXXXX' \
                | dd of="c/$f" bs=1 seek=$((start + (size - start)/2)) \
                     conv=notrunc 2> /dev/null
        fi
        timeout 60 lbmDemFoam -case c > c/log 2>&1
        status=$?
        [ $status -lt 124 ] || fail "$f $damage: ended by a signal or timeout (exit $status)"
        [ $status -ne 0 ] || fail "$f $damage: accepted (exit 0)"
        grep -q "FOAM FATAL" c/log || fail "$f $damage: no FatalError: $(tail -5 c/log)"
        grep -qF "$f" <(sed -n '/FOAM FATAL/,$p' c/log) \
            || fail "$f $damage: the message does not name the file: $(sed -n '/FOAM FATAL/,+6p' c/log)"
        n=$((n + 1))
    done
done
note "ok: $n damaged files refused with the file named; the undamaged restart continued"

echo "PASS"
#------------------------------------------------------------------------------
