#!/bin/bash
#------------------------------------------------------------------------------
# The coupled shear cell at phi = 0.3 (4 D_p box, 6 cells per D_p) after
# 1000 lattice steps with mpirun -np 2 (1 1 2) and 4 (1 1 4 and 2 2 1,
# oversubscribed), against the serial run (np 1: OpenFOAM refuses
# -parallel on one process). Every process steps all the particles and
# sums the hydrodynamic forces of its own block.
# - Split across the gap (1 1 2, 1 1 4), the sums are taken in the serial sum's
#   order: particles, fluid and contact stresses are bitwise those of the
#   serial run; the fluid's plate stress to 1e-14 (the serial run's wall
#   sums are reductions over its threads).
# - Split across x and y (2 2 1), the sums over the processes come in
#   another order: round-off, with the bounds asserted here (the measured
#   values are in doc/parallel.md): particle positions |dx|/D < 1e-10,
#   velocities |dv|/max|v| < 1e-9; fluid velocity |dU|/max|U| < 1e-9;
#   plate stress, fluid part < 1e-9 and contact part < 1e-8 of the
#   column's largest value, over every step.
# A parallel run restarts from its processor directories bitwise, and its
# function objects write one .dat in the case, with the serial columns.
# solidFractionInterval above 1 (serial only) is refused.
#------------------------------------------------------------------------------
. "$LBMDEMFOAM_PROJECT_DIR/tests/cases/caseFunctions"

vti="$LBMDEMFOAM_PROJECT_DIR/platforms/$WM_OPTIONS/testTools/readVtkImage"

smallShearCell base
setEntry base/system/shearCellDict writeVTK yes
shearCellSetup -case base > base/log.shearCellSetup 2>&1 || fail "shearCellSetup failed"
createParticles -case base > base/log.createParticles 2>&1 || fail "createParticles failed"
latticeSteps base 1000 500
nP=$(sed -n 's/^ *\([0-9]*\) particles, phi reached.*/\1/p' base/log.createParticles | head -1)
[ -n "$nP" ] || fail "no particle count in log.createParticles: $(tail -3 base/log.createParticles)"
ids="($(seq -s ' ' 0 $((nP - 1))))"
setEntry base/system/controlDict functions/track \
    "{ type particleTrack; libs (demFunctionObjects); ids $ids; writeControl writeTime; writePrecision 17; log false; }"

for c in ser p112 p114 p221
do
    rm -rf $c; mkdir $c; cp -r base/system base/constant base/0 $c/
done
runCase ser || fail "serial run failed: $(tail -5 ser/log.lbmDemFoam)"
final=$(latestTime ser)
times=($(foamListTimes -case ser -noZero))
note "serial: $nP particles, written times ${times[*]}"
grep -q "^ *$nP spheres" ser/log.lbmDemFoam || fail "expected $nP spheres in the serial log"

decompose p112 "(1 1 2)"
decompose p114 "(1 1 4)"
decompose p221 "(2 2 1)"
for c in p112 p114 p221
do
    np=$(echo ${c#p} | sed 's/./& /g' | awk '{ print $1*$2*$3 }')
    runParallel $c $np || fail "$c: parallel run failed: $(tail -5 $c/log.lbmDemFoam)"
    checkGrep $c/log.lbmDemFoam "every process holds and steps all particles" "$c: the log says the particles are not decomposed"
done

for c in p112 p114 p221
do
    # Particles: positions and velocities of every particle at the end
    a=ser/postProcessing/track/0/track.dat
    b=$c/postProcessing/track/0/track.dat
    [ -f "$b" ] || fail "$c wrote no track.dat in the case's postProcessing"
    D=$(sed -n 's/.*D in \[\([0-9.e+-]*\),.*/\1/p' ser/log.lbmDemFoam | head -1)
    read dx dv < <(trackDiff $a $b $nP $D)

    # Fluid velocity at the end, the whole lattice
    "$vti" "ser/VTK/fluid_$final.vti" U | sed 1,3d > s.txt || fail "cannot read the serial fluid VTK"
    "$vti" "$c/VTK/fluid_$final.pvti" U | sed 1,3d > p.txt || fail "cannot read $c's fluid pieces"
    read d s < <(maxDiff s.txt p.txt 2 4)
    dU=$(awk -v d="$d" -v s="$s" 'BEGIN { printf "%.3e", d/s }')

    # Plate stresses at every step: fluid and contact parts of both plates
    sa=ser/postProcessing/stress/0/stress.dat
    sb=$c/postProcessing/stress/0/stress.dat
    [ -f "$sb" ] || fail "$c wrote no stress.dat in the case's postProcessing"
    cmp -s <(grep '^#' $sa) <(grep '^#' $sb) || fail "$c: stress.dat columns differ from serial"
    [ "$(grep -vc '^#' $sa)" -eq "$(grep -vc '^#' $sb)" ] || fail "$c: stress.dat has another number of steps"
    tf=$(relDiff $sa $sb 2 6 10 14)
    tc=$(relDiff $sa $sb 3 7 11 15)
    note "$c: particles |dx|/D $dx, |dv|/max|v| $dv; fluid |dU|/max|U| $dU; plate stress fluid $tf, contact $tc"

    if [ $c != p221 ]
    then
        for v in "$dx:particle positions" "$dv:particle velocities" "$dU:fluid velocity" "$tc:plate stress, contact part"
        do
            [ "${v%%:*}" = "0.000e+00" ] || fail "$c: ${v#*:} differ from serial by ${v%%:*}, expected bitwise equal"
        done
        note "ok: $c particles, fluid and contact stress bitwise equal to serial"
        checkLess "$tf" 1e-14 "$c plate stress, fluid part"
    else
        checkLess "$dx" 1e-10 "$c particle positions"
        checkLess "$dv" 1e-9 "$c particle velocities"
        checkLess "$dU" 1e-9 "$c fluid velocity"
        checkLess "$tf" 1e-9 "$c plate stress, fluid part"
        checkLess "$tc" 1e-8 "$c plate stress, contact part"
    fi
done
ls p221/VTK/particles*.vtp.series > /dev/null 2>&1 || fail "no particle VTK series in the parallel case's VTK/"
note "ok: particles' VTK written once, in the case's VTK/"

# Restart from the processor directories of the half-way time: bitwise
mid=${times[0]}
caseFrom p112 r $mid
setEntry r/system/controlDict startFrom latestTime
runParallel r 2 || fail "restarted parallel run failed: $(tail -5 r/log.lbmDemFoam)"
checkGrep r/log.lbmDemFoam "initial state: read .*processor0/$mid/fluid/state" "restarted from processor0/$mid"
for p in 0 1
do
    for f in fluid/state particles/state particles/contacts coupling/state
    do
        cmp -s p112/processor$p/$final/$f r/processor$p/$final/$f \
            || fail "restart: processor$p/$final/$f differs from the uninterrupted run"
    done
done
note "ok: restarted run's fluid, particle, contact and coupling states at $final bitwise equal to the uninterrupted one"

# A serial state continued in parallel, and a parallel one serially,
# through decomposeState: the serial run's half-way time split (1 1 2) and
# continued on 2 processes ends with the serial run's particles and fluid,
# bitwise; p112's half-way time joined and continued serially ends with the
# serial run's state files, bitwise
caseFrom p112 sd
cp -r ser/$mid sd/
setEntry sd/system/controlDict startFrom latestTime
decomposeState -case sd > sd/log.decomposeState 2>&1 \
    || fail "decomposeState failed: $(tail -5 sd/log.decomposeState)"
checkGrep sd/log.decomposeState "Decomposing time $mid (.*) into 2 processors" "decomposeState took the latest time"
runParallel sd 2 || fail "the decomposed serial state did not continue in parallel: $(tail -5 sd/log.lbmDemFoam)"
checkGrep sd/log.lbmDemFoam "initial state: read .*processor0/$mid/fluid/state" "continued from processor0/$mid"
cmp -s <(tail -1 ser/postProcessing/track/0/track.dat) <(tail -1 sd/postProcessing/track/$mid/track.dat) \
    || fail "serial state continued in parallel: the particles at the end differ from the serial run's"
"$vti" "sd/VTK/fluid_$final.pvti" U | sed 1,3d > p.txt || fail "cannot read sd's fluid pieces"
"$vti" "ser/VTK/fluid_$final.vti" U | sed 1,3d > s.txt || fail "cannot read the serial fluid VTK"
read d s < <(maxDiff s.txt p.txt 2 4)
[ "$d" = "0.000e+00" ] || fail "serial state continued in parallel: the fluid velocity differs by $d"
note "ok: the serial state at $mid decomposed and continued on 2 processes: particles and fluid at $final bitwise those of the serial run"

caseFrom p112 sr $mid
setEntry sr/system/controlDict startFrom latestTime
decomposeState -case sr -reconstruct > sr/log.reconstruct 2>&1 \
    || fail "decomposeState -reconstruct failed: $(tail -5 sr/log.reconstruct)"
if decomposeState -case sr -reconstruct > sr/log.again 2>&1
then
    fail "a second -reconstruct over the time it wrote was not refused"
fi
checkGrep sr/log.again "sr/$mid.* exists already.*-overwrite" "the refusal to overwrite"
rm -rf sr/processor*
runCase sr || fail "the reconstructed state did not continue serially: $(tail -5 sr/log.lbmDemFoam)"
for f in fluid/state particles/state particles/contacts coupling/state
do
    cmp -s ser/$final/$f sr/$final/$f \
        || fail "parallel state continued serially: $final/$f differs from the serial run's"
done
note "ok: p112's state at $mid reconstructed and continued serially: fluid, particle, contact and coupling states at $final bitwise the serial run's"

# Only the fluid is split: any other file that differs between the
# processors is refused, with the file named
caseFrom p221 sb $mid
decomposeState -case sb -reconstruct > sb/log.reconstruct 2>&1 \
    || fail "decomposeState -reconstruct of the 2 2 1 split failed: $(tail -5 sb/log.reconstruct)"
rm -rf sb/$mid
echo "// changed" >> sb/processor2/$mid/particles/contacts
if decomposeState -case sb -reconstruct > sb/log.bad 2>&1
then
    fail "processors with different particle contacts were reconstructed"
fi
checkGrep sb/log.bad "processor2/$mid/particles/contacts.* differs from" "the refusal names the file that differs"
note "ok: the 2 2 1 split reconstructed; a processor's file that differs is refused, named"

# The kept geometry of solidFractionInterval is serial only: refused
caseFrom p112 k
addEntry k/constant/couplingProperties solidFractionInterval 2
if runParallel k 2
then
    fail "solidFractionInterval 2 was not refused in a decomposed run"
fi
checkGrep k/log.lbmDemFoam "solidFractionInterval 2 in a decomposed run" "solidFractionInterval refused in parallel"
checkGrep k/log.lbmDemFoam "couplingProperties" "the refusal names the file"

echo "PASS"
#------------------------------------------------------------------------------
