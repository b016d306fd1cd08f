#!/bin/bash
#------------------------------------------------------------------------------
# lbmDemFoam case test: the particles split between processes with the box
# (dem::particleExchange: own particles by their centres' blocks, ghost
# copies within 2 rMax + skin, migration with the contact histories at the
# list builds) against the same dense dry shear box stepped whole on one
# process (tests/tools/demDecomposition, 1485 particles, phi 0.55, mu 0.5,
# rolling friction, plates in z, periodic x and y).
# Split across a periodic direction (2 1 1), across the plates (1 1 2),
# into 2 x 2 (2 2 1, 4 processes oversubscribed) and into four thin blocks
# along x (4 1 1, each 2.5 Dmax wide): after 1000 DEM steps (15 list
# builds) every particle is owned by one process, and positions agree to
# |dx|/Dmax < 1e-11, velocities and angular velocities to 1e-10 of the
# shear speed and of the largest spin, and the wall forces summed over the
# processes at every step to 1e-10. The differences are round-off growing
# in a chaotic flow: the tool prints, beside them, the whole run on two
# threads against one (their forces summed in another order too), which
# is of the same size (5e-13 of Dmax at step 1000, 2e-10 at 3000).
#------------------------------------------------------------------------------
. "$LBMDEMFOAM_PROJECT_DIR/tests/cases/caseFunctions"

tool="$LBMDEMFOAM_PROJECT_DIR/platforms/$WM_OPTIONS/testTools/demDecomposition"
[ -x "$tool" ] || fail "the test tool $tool is not built"
[ "$(id -u)" -eq 0 ] && export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

for blocks in "(2 1 1)" "(1 1 2)" "(2 2 1)" "(4 1 1)"
do
    c=case$(echo "$blocks" | tr -d '() ')
    mkdir -p $c/system
    decompose $c "$blocks"
    np=$(echo "$blocks" | tr -d '()' | awk '{ print $1*$2*$3 }')
    OMP_NUM_THREADS=1 OMP_WAIT_POLICY=passive mpirun -np $np --oversubscribe "$tool" -case $c \
        -parallel -blocks "$blocks" -steps 1000 -xTol 1e-11 -vTol 1e-10 \
        > $c/log 2>&1 || fail "blocks $blocks: $(grep -E 'twice|max|FAIL|rror' $c/log | tr '\n' ';')"
    checkGrep $c/log "owned twice 0, by none 0" "blocks $blocks: every particle owned once"
    checkGrep $c/log "15 list builds" "blocks $blocks: the list was rebuilt (and particles migrated)"
    note "blocks $blocks: $(grep -E "^max|start" $c/log | tr "\n" ";")"
done
exit 0
