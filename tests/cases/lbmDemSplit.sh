#!/bin/bash
#------------------------------------------------------------------------------
# The coupled shear cell at phi = 0.3 (4 D_p box, 6 cells per D_p) with the
# particles split between the processes (particlesProperties decomposition
# split): each process imprints its own spheres and its ghosts on its block
# of the lattice, and the ghosts' forces are added to their owners'.
# After 1000 lattice steps with mpirun -np 2 (2 1 1) and 4 (2 2 1,
# oversubscribed), against the serial run, with the round-off bounds of the
# replicated parallel test (lbmDemParallel): particle positions
# |dx|/D < 1e-10, velocities |dv|/max|v| < 1e-9; plate stress, fluid part
# < 1e-9 and contact part < 1e-8 of the column's largest value, over every
# step; the hydrodynamic force and the momentum balance (function objects
# summed over the processes) < 1e-8 of their largest. The same with
# lubrication on 2 processes.
# -postProcess of a split run gives the serial -postProcess to round-off.
# A split coupled run restarts from its processor directories bitwise; its
# state joins into a serial one and a serial one splits (decomposeState).
# The watchdog stops a split run with every process's last good state,
# from which the rerun with the fix continues.
# Refused before step 1: particleMotion fixed with split particles, and
# ghosts too close for lubrication's pairs (ghostMargin 0).
#------------------------------------------------------------------------------
. "$LBMDEMFOAM_PROJECT_DIR/tests/cases/caseFunctions"

smallShearCell base packed
latticeSteps base 1000 500
nP=$(sed -n 's/^ *\([0-9]*\) particles, phi reached.*/\1/p' base/log.createParticles | head -1)
[ -n "$nP" ] || fail "no particle count in log.createParticles: $(tail -3 base/log.createParticles)"
ids="($(seq -s ' ' 0 $((nP - 1))))"
setEntry base/system/controlDict functions/track \
    "{ type particleTrack; libs (demFunctionObjects); ids $ids; writeControl writeTime; writePrecision 17; log false; }"
setEntry base/system/controlDict functions/forces \
    "{ type hydrodynamicForces; libs (couplingFunctionObjects); writeControl timeStep; writeInterval 10; writePrecision 17; log false; }"
setEntry base/system/controlDict functions/momentum \
    "{ type momentumBalance; libs (couplingFunctionObjects); writeControl timeStep; writeInterval 10; writePrecision 17; log false; }"

# lub: the same with lubrication (its default cut-offs)
caseFrom base lub
setEntry lub/constant/couplingProperties lubrication "{ type NguyenLadd; }"
for c in ser s211 s221 lubSer lubS211
do
    src=base
    case $c in lub*) src=lub ;; esac
    caseFrom $src $c
done
runCase ser || fail "serial run failed: $(tail -5 ser/log.lbmDemFoam)"
runCase lubSer || fail "serial run with lubrication failed: $(tail -5 lubSer/log.lbmDemFoam)"
D=$(sed -n 's/.*D in \[\([0-9.e+-]*\),.*/\1/p' ser/log.lbmDemFoam | head -1)
final=$(latestTime ser)
times=($(foamListTimes -case ser -noZero))

decompose s211 "(2 1 1)"
decompose s221 "(2 2 1)"
decompose lubS211 "(2 1 1)"
for c in s211 s221 lubS211
do
    addEntry $c/constant/particlesProperties decomposition split
    np=$(awk '/^ *coeffs/ { gsub(/[^0-9 ]/, " "); print $1*$2*$3 }' $c/system/decomposeParDict)
    runParallel $c $np || fail "$c: split coupled run failed: $(tail -5 $c/log.lbmDemFoam)"
    checkGrep $c/log.lbmDemFoam "each imprints its own and its ghosts" "$c: the log says the particles are split"
done

for c in s211 s221 lubS211
do
    s=ser
    [ $c = lubS211 ] && s=lubSer
    read dx dv < <(trackDiff $s/postProcessing/track/0/track.dat $c/postProcessing/track/0/track.dat $nP $D)
    sa=$s/postProcessing/stress/0/stress.dat
    sb=$c/postProcessing/stress/0/stress.dat
    [ -f "$sb" ] || fail "$c wrote no stress.dat in the case's postProcessing"
    [ "$(grep -vc '^#' $sa)" -eq "$(grep -vc '^#' $sb)" ] || fail "$c: stress.dat has another number of steps"
    tf=$(relDiff $sa $sb 2 6 10 14)
    tc=$(relDiff $sa $sb 3 7 11 15)
    fa=$s/postProcessing/forces/0/forces.dat
    fb=$c/postProcessing/forces/0/forces.dat
    cmp -s <(grep '^#' $fa) <(grep '^#' $fb) || fail "$c: forces.dat columns differ from serial"
    ncol=$(grep -v '^#' $fa | head -1 | wc -w)
    hf=$(relDiff $fa $fb $(seq 2 $ncol))
    ma=$s/postProcessing/momentum/0/momentum.dat
    mb=$c/postProcessing/momentum/0/momentum.dat
    # (the fluid's and the particles' momentum; the total is zero to
    # round-off and has no scale of its own)
    mm=$(relDiff $ma $mb 2 3 4 5 6 7)
    note "$c: particles |dx|/D $dx, |dv|/max|v| $dv; plate stress fluid $tf, contact $tc; hydrodynamic forces $hf; momenta $mm"
    checkLess "$dx" 1e-10 "$c particle positions"
    checkLess "$dv" 1e-9 "$c particle velocities"
    checkLess "$tf" 1e-9 "$c plate stress, fluid part"
    checkLess "$tc" 1e-8 "$c plate stress, contact part"
    checkLess "$hf" 1e-8 "$c hydrodynamic forces"
    checkLess "$mm" 1e-8 "$c fluid and particle momenta"
done

# Restart from the processor directories of the half-way time: bitwise
mid=${times[0]}
caseFrom s211 r $mid
setEntry r/system/controlDict startFrom latestTime
runParallel r 2 || fail "restarted split run failed: $(tail -5 r/log.lbmDemFoam)"
checkGrep r/log.lbmDemFoam "initial state: read .*processor0/$mid/fluid/state" "restarted from processor0/$mid"
for p in 0 1
do
    for f in fluid/state particles/state particles/contacts particles/split coupling/state
    do
        cmp -s s211/processor$p/$final/$f r/processor$p/$final/$f \
            || fail "restart: processor$p/$final/$f differs from the uninterrupted run"
    done
done
note "ok: restarted split run's fluid, particle, contact, split and coupling states at $final bitwise equal to the uninterrupted one"

# Through decomposeState: the split run's half-way time joined (particles
# and the coupling's slaved fluid) and continued serially, and the serial
# run's half-way time continued split, end with the serial run's particles
# to round-off
caseFrom s211 sr $mid
setEntry sr/system/controlDict startFrom latestTime
decomposeState -case sr -reconstruct > sr/log.reconstruct 2>&1 \
    || fail "decomposeState -reconstruct failed: $(tail -5 sr/log.reconstruct)"
checkGrep sr/log.reconstruct "coupling.*: the processors' coupling joined" "the coupling's states joined"
rm -rf sr/processor*
runCase sr || fail "the joined state did not continue serially: $(tail -5 sr/log.lbmDemFoam)"
read dx dv < <(trackDiff ser/postProcessing/track/0/track.dat sr/postProcessing/track/$mid/track.dat $nP $D)
checkLess "$dx" 1e-10 "split state joined and continued serially: particle positions"
checkLess "$dv" 1e-9 "split state joined and continued serially: particle velocities"

caseFrom s211 sd
cp -r ser/$mid sd/
setEntry sd/system/controlDict startFrom latestTime
decomposeState -case sd > sd/log.decomposeState 2>&1 \
    || fail "decomposeState failed: $(tail -5 sd/log.decomposeState)"
runParallel sd 2 || fail "the decomposed serial state did not continue split: $(tail -5 sd/log.lbmDemFoam)"
read dx dv < <(trackDiff ser/postProcessing/track/0/track.dat sd/postProcessing/track/$mid/track.dat $nP $D)
checkLess "$dx" 1e-10 "serial state continued split: particle positions"
checkLess "$dv" 1e-9 "serial state continued split: particle velocities"

# -postProcess on the split run's last time against the serial run's
# -postProcess: the function objects' rows agree to round-off
caseFrom s211 pp $final
caseFrom ser ps
cp -r ser/$final ps/
OMP_NUM_THREADS=1 mpirun -np 2 --oversubscribe lbmDemFoam -case pp -parallel -postProcess -latestTime > pp/log.postProcess 2>&1 \
    || fail "split -postProcess failed: $(tail -5 pp/log.postProcess)"
lbmDemFoam -case ps -postProcess -latestTime > ps/log.postProcess 2>&1 \
    || fail "serial -postProcess failed: $(tail -5 ps/log.postProcess)"
for f in stress momentum coordination
do
    a=ps/postProcessing/$f/$final/$f.dat
    b=pp/postProcessing/$f/$final/$f.dat
    [ -f "$b" ] || fail "split -postProcess wrote no $f.dat"
    ncol=$(grep -v '^#' $a | head -1 | wc -w)
    d=$(relDiff $a $b $(seq 2 $ncol))
    checkLess "$d" 1e-8 "-postProcess of the split run: $f"
done

# The watchdog with split particles (lbmDemWatchdog's case on 2
# processes): the lagged dense shear cell is stopped, every process writes
# its last good state, and the rerun with the fix continues from it past
# the step that failed
copyCase lbmDem/shearCell wd
rm -rf wd/0
setEntry wd/system/shearCellDict phi 0.58
setEntry wd/system/shearCellDict endStrain 0.15
setEntry wd/system/shearCellDict averageFrom 0
addEntry wd/system/shearCellDict writeVTK no
addEntry wd/system/shearCellDict stabilityCheck off
echo 'watchdog { snapshotInterval 50; }' >> wd/constant/fluidProperties
echo 'slavedFluid lagged;' >> wd/constant/couplingProperties
shearCellSetup -case wd > wd/log.shearCellSetup 2>&1 || fail "shearCellSetup failed"
createParticles -case wd > wd/log.createParticles 2>&1 || fail "createParticles failed"
decompose wd "(2 1 1)"
addEntry wd/constant/particlesProperties decomposition split
if runParallel wd 2
then
    fail "the lagged dense split run was not stopped"
fi
step=$(sed -n 's/.* at step \([0-9]*\) (t = .*/\1/p' wd/log.lbmDemFoam | head -1)
[ -n "$step" ] || fail "the watchdog's step is not named: $(grep -A4 FATAL wd/log.lbmDemFoam | head -8)"
checkGrep wd/log.lbmDemFoam "is written to .*processor1/" "every process wrote its last good state"
sed -i 's/^slavedFluid lagged;$/slavedFluid implicit;/' wd/constant/couplingProperties
mv wd/log.lbmDemFoam wd/log.first
runParallel wd 2 || fail "the split rerun with the fix failed: $(grep -A4 FATAL wd/log.lbmDemFoam | head -8)"
last=$(foamDictionary "wd/processor0/$(ls wd/processor0 | sort -g | tail -1)/uniform/time" -entry index -value)
[ "$last" -gt "$step" ] || fail "the split rerun stopped at step $last, before $step"
note "ok: split watchdog stop at step $step; the rerun with the fix continued to step $last"

# Refusals before step 1, naming the file and a setting that works
caseFrom s211 fx
rm -rf fx/processor*
setEntry fx/constant/couplingProperties particleMotion fixed
if runParallel fx 2
then
    fail "particleMotion fixed with split particles was not refused"
fi
checkGrep fx/log.lbmDemFoam "particleMotion fixed with the particles split" "the refusal of fixed particles"
checkGrep fx/log.lbmDemFoam "decomposition replicated" "the refusal names the setting that works"

caseFrom lubS211 gm
rm -rf gm/processor*
addEntry gm/constant/particlesProperties ghostMargin 0
if runParallel gm 2
then
    fail "ghostMargin 0 with lubrication was not refused"
fi
checkGrep gm/log.lbmDemFoam "Ghosts kept within .* below the .* the coupling needs" "the refusal of too close ghosts"
checkGrep gm/log.lbmDemFoam "particlesProperties" "the refusal names the file"
checkGrep gm/log.lbmDemFoam "A value that works: ghostMargin" "the refusal gives a margin that works"
note "ok: fixed particles and ghosts too close for lubrication refused before step 1"

echo "PASS"
#------------------------------------------------------------------------------
