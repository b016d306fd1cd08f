#!/bin/bash
#------------------------------------------------------------------------------
# lbmDemFoam case test: a sheared dense packing run in one go and split in
# two by a restart (startFrom latestTime) ends bitwise identical: particle
# state and contact history (neighbour list, tangential springs, walls),
# and the function-object output after the restart continues the same
# series.
#------------------------------------------------------------------------------
. "$LBMDEMFOAM_PROJECT_DIR/tests/cases/caseFunctions"

setup()
{
    copyCase dem/dryShear "$1"
    cp "$tutorials/dem/dryShear/system/createParticlesDict" "$1/system/"
    setEntry "$1/system/controlDict" endTime 4e-4
    setEntry "$1/system/controlDict" writeInterval 2e-4
    setEntry "$1/system/controlDict" functions/plateStress/writeInterval 100
    createParticles -case "$1" > "$1/log.createParticles" 2>&1 \
        || fail "createParticles ($1)"
}

# One run to 4e-4 s (16000 steps, strain 1.2)
setup whole
runCase whole || fail "unsplit run, see whole/log.lbmDemFoam"

# The same, stopped at 2e-4 s and continued
setup split
setEntry split/system/controlDict endTime 2e-4
runCase split || fail "first half, see split/log.lbmDemFoam"
mid=$(latestTime split)
[ -f "split/$mid/particles/state" ] || fail "no state written at $mid"
[ -f "split/$mid/particles/contacts" ] || fail "no contact history written at $mid"
setEntry split/system/controlDict endTime 4e-4
setEntry split/system/controlDict startFrom latestTime
lbmDemFoam -case split > split/log.restart 2>&1 || fail "restart, see split/log.restart"
checkGrep split/log.restart "initial state: read" "the restart reads the saved state"

end=$(latestTime whole)
[ "$(latestTime split)" = "$end" ] || fail "last times differ: $end and $(latestTime split)"
note "restart at t = $mid, end at t = $end"

for f in state contacts
do
    cmp -s "whole/$end/particles/$f" "split/$end/particles/$f" \
        || fail "particles/$f at $end differs between the unsplit and split runs"
    note "ok: $end/particles/$f bitwise identical"
done

# Plate stresses after the restart: the same lines as the unsplit run
grep -v '^#' "split/postProcessing/plateStress/$mid/plateStress.dat" > after.split
grep -v '^#' whole/postProcessing/plateStress/0/plateStress.dat \
    | tail -n "$(wc -l < after.split)" > after.whole
[ -s after.split ] || fail "no plate stress written after the restart"
cmp -s after.split after.whole \
    || fail "plate stress after the restart differs from the unsplit run"
note "ok: $(wc -l < after.split) plate-stress lines after the restart identical"

# The neighbour list was rebuilt and the particles sorted during the run
builds=$(grep -o 'list builds [0-9]*' whole/log.lbmDemFoam | tail -1 | awk '{print $3}')
checkRange "$builds" 20 1e9 "neighbour-list builds in the run"
#------------------------------------------------------------------------------
