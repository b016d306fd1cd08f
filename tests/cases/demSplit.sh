#!/bin/bash
#------------------------------------------------------------------------------
# lbmDemFoam case test: particles alone in parallel, split between the
# processes (decomposition split, the default without a coupling), on the
# dry shear tutorial (511 spheres, phi 0.55, plates in z), 1000 DEM steps:
# - np 2 (2 1 1) and np 4 (2 2 1, oversubscribed) against the serial run:
#   every particle's position to |dx|/D < 1e-11 and velocity to 1e-10 of
#   the largest, the plate stresses at every 10th step to 1e-10 of the
#   largest (round-off: a particle's forces are summed in another order);
# - a split run restarted half-way from its processor directories ends
#   bitwise where the unsplit one does (state, contacts and split files);
# - a serial state decomposed (decomposeState) and continued split, and a
#   split state reconstructed (decomposeState -reconstruct) and continued
#   serially, end as the serial run does, to the same bounds;
# - the VTK output is a piece per process with a .pvtp summary that VTK's
#   reader opens as all particles, each once;
# - a serial run refuses a processor's split state, naming what to do, and
#   an unknown decomposition is refused, naming the allowed ones (a coupled
#   case with the particles split: test lbmDemSplit).
#------------------------------------------------------------------------------
. "$LBMDEMFOAM_PROJECT_DIR/tests/cases/caseFunctions"

copyCase dem/dryShear base
cp "$tutorials/dem/dryShear/system/createParticlesDict" base/system/
createParticles -case base > base/log.createParticles 2>&1 || fail "createParticles"
nP=$(sed -n 's/^ *\([0-9]*\) particles, phi reached.*/\1/p' base/log.createParticles | head -1)
[ -n "$nP" ] || fail "no particle count in log.createParticles"
ids="($(seq -s ' ' 0 $((nP - 1))))"
setEntry base/system/controlDict writeControl timeStep
setEntry base/system/controlDict writeInterval 500
setEntry base/system/controlDict endTime 2.4994e-5           # 1000 steps (dt 2.49944e-8)
setEntry base/system/controlDict functions/plateStress/writeInterval 10
setEntry base/system/controlDict functions/track \
    "{ type particleTrack; libs (demFunctionObjects); ids $ids; writeControl writeTime; writePrecision 17; log false; }"

for c in ser p211 p221 r
do
    rm -rf $c; mkdir $c; cp -r base/system base/constant base/0 $c/
done
runCase ser || fail "serial run failed: $(tail -5 ser/log.lbmDemFoam)"
times=($(foamListTimes -case ser))
[ "${#times[@]}" -eq 2 ] || fail "expected 2 written times, found ${times[*]}"
mid=${times[0]}; end=${times[1]}
D=$(sed -n 's/.*D in \[\([0-9.e+-]*\),.*/\1/p' ser/log.lbmDemFoam | head -1)
note "serial: $nP particles, written times ${times[*]}"

# compareToSerial <case> <what>: the particles at the end and the plate
# stresses of every step against the serial run
compareToSerial()
{
    local a=ser/postProcessing/track/0/track.dat b=$1/postProcessing/track/$2/track.dat
    [ -f "$b" ] || fail "$1 wrote no $b"
    read dx dv < <(trackDiff $a $b $nP $D)
    local sa=ser/postProcessing/plateStress/0/plateStress.dat
    local sb=$1/postProcessing/plateStress/$2/plateStress.dat
    local n=$(grep -vc '^#' $sb)
    grep -v '^#' $sa | tail -n $n > $1/serialStress
    local ts=$(relDiff $1/serialStress $sb 2 3 4 5 6 7 8 9)
    note "$1: |dx|/D $dx, |dv|/max|v| $dv, plate stress $ts ($n lines)"
    checkLess "$dx" 1e-11 "$1: particle positions"
    checkLess "$dv" 1e-10 "$1: particle velocities"
    checkLess "$ts" 1e-10 "$1: plate stresses"
}

decompose p211 "(2 1 1)"
decompose p221 "(2 2 1)"
runParallel p211 2 || fail "p211: parallel run failed: $(tail -5 p211/log.lbmDemFoam)"
runParallel p221 4 || fail "p221: parallel run failed: $(tail -5 p221/log.lbmDemFoam)"
for c in p211 p221
do
    checkGrep $c/log.lbmDemFoam "particles are split between the processes" "$c: the log says the particles are split"
    checkGrep $c/log.lbmDemFoam "^ *$nP spheres" "$c: all $nP spheres counted"
    [ -f $c/processor1/$end/particles/split ] || fail "$c: no particles/split at $end"
    compareToSerial $c 0
done
# VTK: a piece per process, their summary read by VTK as all particles once
vtp="$LBMDEMFOAM_PROJECT_DIR/platforms/$WM_OPTIONS/testTools/readVtkParticles"
[ -f p221/VTK/particles.pvtp.series ] || fail "no particles.pvtp.series in p221's VTK/"
last=$(ls p221/VTK/particles_*.pvtp | sort -t_ -k2 -g | tail -1)
[ -f "${last%.pvtp}/particles_3.vtp" ] || fail "no piece of processor 3 beside $last"
"$vtp" "$last" > p221/log.readVtk 2>&1 || fail "VTK cannot read $last: $(cat p221/log.readVtk)"
checkGrep p221/log.readVtk "^points $nP$" "the pieces of $(basename $last) hold $nP particles"
checkGrep p221/log.readVtk "^ids 0 $((nP - 1)) $nP$" "each particle once in the pieces"

# Split run restarted half-way: bitwise
decompose r "(2 1 1)"
setEntry r/system/controlDict endTime 1.2497e-5
runParallel r 2 || fail "first half of the split run failed"
setEntry r/system/controlDict endTime 2.4994e-5
setEntry r/system/controlDict startFrom latestTime
runParallel r 2 || fail "restarted split run failed: $(tail -5 r/log.lbmDemFoam)"
checkGrep r/log.lbmDemFoam "initial state: read .*processor0/$mid/particles/state" "the restart reads the processor's state"
for p in 0 1
do
    for f in state contacts split
    do
        cmp -s r/processor$p/$end/particles/$f p211/processor$p/$end/particles/$f \
            || fail "processor$p/$end/particles/$f differs between the restarted and the unsplit split run"
    done
done
note "ok: restarted split run bitwise (state, contacts, split of both processors)"

# Serial -> split and split -> serial through decomposeState
rm -rf d; mkdir d; cp -r base/system base/constant base/0 d/; cp -r ser/$mid d/
decompose d "(2 1 1)"
decomposeState -case d > d/log.decomposeState 2>&1 || fail "decomposeState: $(tail -3 d/log.decomposeState)"
setEntry d/system/controlDict startFrom latestTime
runParallel d 2 || fail "split run from the decomposed serial state failed: $(tail -5 d/log.lbmDemFoam)"
compareToSerial d $mid

rm -rf j; mkdir j; cp -r base/system base/constant base/0 j/; mkdir j/processor0 j/processor1
cp -r p211/processor0/$mid j/processor0/; cp -r p211/processor1/$mid j/processor1/
decompose j "(2 1 1)"
decomposeState -case j -reconstruct > j/log.decomposeState 2>&1 || fail "decomposeState -reconstruct: $(tail -3 j/log.decomposeState)"
checkGrep j/log.decomposeState "particles joined" "-reconstruct joins the split particles"
setEntry j/system/controlDict startFrom latestTime
runCase j || fail "serial run from the joined state failed: $(tail -5 j/log.lbmDemFoam)"
compareToSerial j $mid

# Refusals: a processor's split state in a serial run; an unknown
# decomposition (in a coupled case too, and in a serial run)
rm -rf s; mkdir s; cp -r base/system base/constant s/; cp -r p211/processor0/$mid s/
setEntry s/system/controlDict startFrom latestTime
runCase s && fail "a serial run accepted one processor's split particle state"
checkGrep s/log.lbmDemFoam "part of a run that split the particles" "a serial run refuses a split state"
checkGrep s/log.lbmDemFoam "decomposeState -reconstruct" "the refusal names the utility"

smallShearCell cpl packed
addEntry cpl/constant/particlesProperties decomposition splitted
runCase cpl && fail "a coupled case accepted decomposition splitted"
checkGrep cpl/log.lbmDemFoam "Unknown decomposition 'splitted'. Allowed: split" "an unknown decomposition is refused, naming the allowed"
checkGrep cpl/log.lbmDemFoam "particlesProperties" "the refusal names the file"
exit 0
