#!/bin/bash
#------------------------------------------------------------------------------
# mpirun -np N lbmDemFoam -parallel on the fluid alone (Couette flow with a
# body force, TRT): split across the walls' direction (1 1 2), across a
# periodic direction whose two neighbours are one process (2 1 1), and into
# four blocks (2 2 1, oversubscribed; also with D3Q19 in single precision),
# the fluid fields at the end are bitwise those of the serial run, the wall
# stresses agree to 12 digits and the plane-averaged profile to 14. A parallel run restarts from its processor directories
# bitwise (and refuses another decomposition); SIGTERM stops every process
# at one written time; -postProcess runs in parallel; the watchdog stops
# it at the serial run's step and cell; states of the other kind of run
# (serial or parallel), a wrong process count and a graph method are
# refused.
#------------------------------------------------------------------------------
. "$LBMDEMFOAM_PROJECT_DIR/tests/cases/caseFunctions"

vti="$LBMDEMFOAM_PROJECT_DIR/platforms/$WM_OPTIONS/testTools/readVtkImage"

copyCase lbm/couette ser
setEntry ser/constant/fluidProperties acceleration "(50 0 0)"
setEntry ser/constant/fluidProperties collision TRT
setEntry ser/system/controlDict writeControl timeStep
setEntry ser/system/controlDict writeInterval 101
setEntry ser/system/controlDict endTime 0.000172     # 304 steps
setEntry ser/system/controlDict functions/wallStress/writeInterval 1
runCase ser || fail "serial run failed"
times=($(foamListTimes -case ser -noZero))
final=${times[2]}
note "serial: written times ${times[*]}"

# D3Q19 (edge links to the diagonal neighbours) in single precision
rm -rf ser19; mkdir ser19; cp -r ser/system ser/constant ser19/
setEntry ser19/constant/fluidProperties lattice D3Q19
addEntry ser19/constant/fluidProperties precision single
runCase ser19 || fail "serial D3Q19 single run failed"


# compareToSerial <case> [serial case]: fields bitwise, wall stress to 12
# digits, profile to 14 (both summed in double, also in single precision)
compareToSerial()
{
    local c=$1 ser=${2:-ser}
    [ -f "$c/VTK/fluid_$final.pvti" ] || fail "$c wrote no fluid_$final.pvti"
    for f in rho U
    do
        "$vti" "$ser/VTK/fluid_$final.vti" $f > s.txt || fail "cannot read the serial VTK"
        "$vti" "$c/VTK/fluid_$final.pvti" $f > p.txt || fail "cannot read $c's pieces as one image"
        cmp -s s.txt p.txt || fail "$c: field $f at $final differs from serial: $(diff s.txt p.txt | head -3)"
    done
    note "ok: $c fields rho and U at $final bitwise equal to serial ($(($(wc -l < p.txt) - 3)) cells)"

    paste <(grep -v '^#' $ser/postProcessing/wallStress/0/wallStress.dat) \
          <(grep -v '^#' "$c/postProcessing/wallStress/0/wallStress.dat") \
        | awk '{ n = NF/2; if ($1 != $(n + 1)) bad = 1
                 for (k = 2; k <= n; ++k) { a = $k; b = $(k + n); s = (a < 0 ? -a : a); d = a - b; if (d < 0) d = -d
                     if (s > 1e-6 && d/s > m) m = d/s } ++lines }
               END { printf "%d %.3e %d\n", lines, m, bad }' > cmp.txt
    read lines rel bad < cmp.txt
    [ "$lines" -ge 300 ] && [ "$bad" -eq 0 ] || fail "$c: wallStress.dat has $lines lines or other times than serial"
    checkLess "$rel" 1e-12 "$c wall stress relative difference over $lines steps"
    note "ok: $c wall stress agrees to $rel over $lines steps"

    paste "$ser/postProcessing/profile/$final/profile.dat" "$c/postProcessing/profile/$final/profile.dat" \
        | awk '!/^#/ { n = NF/2; for (k = 1; k <= n; ++k) { s = ($k < 0 ? -$k : $k); d = $k - $(k + n); if (d < 0) d = -d; if (s > 1e-6 && d/s > m) m = d/s } }
               END { printf "%.3e\n", m }' > prof.txt
    checkLess "$(cat prof.txt)" 1e-14 "$c profile relative difference"
}

for split in "1 1 2" "2 1 1" "2 2 1"
do
    c="p${split// /}"
    rm -rf "$c"; mkdir "$c"; cp -r ser/system ser/constant "$c"/
    decompose "$c" "($split)"
    np=$(echo $split | awk '{ print $1*$2*$3 }')
    runParallel "$c" "$np" || fail "$c: parallel run failed: $(tail -5 "$c/log.lbmDemFoam")"
    checkGrep "$c/log.lbmDemFoam" "split into ${split// / x } blocks" "$c split into $split blocks"
    [ -f "$c/processor$((np - 1))/$final/fluid/state" ] || fail "$c: no state in processor$((np - 1))/$final"
    compareToSerial "$c"
done

c=p221_19
rm -rf $c; mkdir $c; cp -r ser19/system ser19/constant $c/
decompose $c "(2 2 1)"
runParallel $c 4 || fail "$c: parallel run failed: $(tail -5 $c/log.lbmDemFoam)"
compareToSerial $c ser19

# Restart from the processor directories after an odd and an even step count
for k in 0 1
do
    r="restart$k"
    caseFrom p112 "$r" "${times[$k]}"
    setEntry "$r/system/controlDict" startFrom latestTime
    runParallel "$r" 2 || fail "$r: restarted run failed: $(tail -5 "$r/log.lbmDemFoam")"
    checkGrep "$r/log.lbmDemFoam" "initial state: read .*processor0/${times[$k]}/fluid/state" \
        "$r restarted from processor0/${times[$k]}"
    for p in 0 1
    do
        cmp "p112/processor$p/$final/fluid/state" "$r/processor$p/$final/fluid/state" \
            || fail "$r: processor$p state at $final differs from the unsplit run"
    done
    note "ok: $r states at $final bitwise equal to the uninterrupted parallel run"
done

# Another decomposition than the saved run's is refused at the restart
caseFrom p112 redec "${times[0]}"
setEntry redec/system/controlDict startFrom latestTime
decompose redec "(2 1 1)"
runParallel redec 2 && fail "a restart with another decomposition was accepted"
checkGrep redec/log.lbmDemFoam "saved state is block .* of a split \(1 1 2\); this run splits the lattice into \(2 1 1\)" "restart with another decomposition refused"

# A processor's state copied into a serial case is refused, with the
# conversion named
caseFrom p112 proc2ser
cp -r "p112/processor1/${times[0]}" proc2ser/
rm -f proc2ser/system/decomposeParDict
setEntry proc2ser/system/controlDict startFrom latestTime
runCase proc2ser && fail "a serial run from a processor's state was accepted"
checkGrep proc2ser/log.lbmDemFoam "saved state is block \(0 0 [0-9]*\) of a split \(1 1 2\), written by a parallel run; this run is serial" "a processor's state refused by a serial run"
checkGrep proc2ser/log.lbmDemFoam "decomposeState -reconstruct, or continue with mpirun -np 2" "the refusal names the conversion"

# SIGTERM to mpirun: every process writes the same time and stops cleanly
rm -rf sig; mkdir sig; cp -r p112/system p112/constant sig/
setEntry sig/system/controlDict endTime 1
setEntry sig/system/controlDict functions/wallStress/writeInterval 100
[ "$(id -u)" -eq 0 ] && export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

# startInBackground <case>: mpirun -np 2 in the background, its pid in
# $pid, returning once the time loop has run for a second
startInBackground()
{
    OMP_NUM_THREADS=1 mpirun -np 2 --oversubscribe lbmDemFoam -case "$1" -parallel > "$1/log.lbmDemFoam" 2>&1 &
    pid=$!
    for i in $(seq 100)
    do
        grep -q "^Starting time loop" "$1/log.lbmDemFoam" 2>/dev/null && break
        sleep 0.1
    done
    sleep 1
}

startInBackground sig
kill -TERM $pid
wait $pid
checkGrep sig/log.lbmDemFoam "Signal 15 caught: writing the current state and stopping" "SIGTERM caught"
checkGrep sig/log.lbmDemFoam "^Finalising parallel run" "parallel run finalised cleanly"
t0=$(ls sig/processor0 | grep -v '^0$' | sort -g | tail -1)
t1=$(ls sig/processor1 | grep -v '^0$' | sort -g | tail -1)
[ -n "$t0" ] && [ "$t0" = "$t1" ] || fail "the processes wrote different times: '$t0' and '$t1'"
[ -f sig/processor0/$t0/fluid/state ] && [ -f sig/processor1/$t1/fluid/state ] \
    || fail "no state at the interrupted time $t0"
note "ok: both processes wrote their state at t = $t0 and stopped"

# SIGTERM to the second process alone (as when mpirun's forwarding reaches
# it first): the master, which caught nothing, reports it and both stop at
# one written time
rm -rf sig1; mkdir sig1; cp -r sig/system sig/constant sig1/
startInBackground sig1
rank1=
for c in $(pgrep -P $pid)
do
    tr '\0' '\n' < /proc/$c/environ 2>/dev/null | grep -qx 'OMPI_COMM_WORLD_RANK=1' && rank1=$c
done
[ -n "$rank1" ] || { kill -TERM $pid; wait $pid; fail "no process of rank 1 among mpirun's children"; }
kill -TERM $rank1
wait $pid || fail "the run stopped by a signal to rank 1 exited with an error: $(tail -5 sig1/log.lbmDemFoam)"
checkGrep sig1/log.lbmDemFoam "Signal 15 caught: writing the current state and stopping" "SIGTERM to rank 1 reported by the master"
t0=$(ls sig1/processor0 | grep -v '^0$' | sort -g | tail -1)
t1=$(ls sig1/processor1 | grep -v '^0$' | sort -g | tail -1)
[ -n "$t0" ] && [ "$t0" = "$t1" ] && [ -f sig1/processor0/$t0/uniform/complete ] \
    || fail "after a signal to rank 1 the processes wrote '$t0' and '$t1'"
note "ok: a signal to rank 1 alone stopped both at t = $t0"

# -postProcess in parallel: the wall stress of the latest time, as serial
lbmDemFoam -case ser -postProcess -latestTime > ser/log.postProcess 2>&1 \
    || fail "serial -postProcess failed"
runParallel p112 2 -postProcess -latestTime || fail "parallel -postProcess failed: $(tail -5 p112/log.lbmDemFoam)"
a=$(ls ser/postProcessing/wallStress/0/wallStress_*.dat 2>/dev/null | head -1)
b=$(ls p112/postProcessing/wallStress/0/wallStress_*.dat 2>/dev/null | head -1)
[ -n "$b" ] || fail "parallel -postProcess wrote no wall stress"
paste <(grep -v '^#' "$a") <(grep -v '^#' "$b") \
    | awk '{ n = NF/2; for (k = 2; k <= n; ++k) { s = ($k < 0 ? -$k : $k); d = $k - $(k + n); if (d < 0) d = -d; if (s > 1e-6 && d/s > m) m = d/s } }
           END { printf "%.3e\n", m }' > pp.txt
checkLess "$(cat pp.txt)" 1e-12 "parallel -postProcess wall stress against serial"

# The watchdog in parallel: an unstable cavity (BGK, Ma 0.3) stops at the
# step and cell of the serial run, and every process writes its block of
# the last good state
copyCase lbm/couette cav
p=cav/constant/fluidProperties
setEntry $p collision BGK
removeEntry $p tau
addEntry $p Ma 0.3
setEntry $p writeVTK no
addEntry $p watchdog "{ snapshotInterval 4; }"
setEntry cav/constant/boxProperties L "(3.2e-4 3.2e-4 3.2e-4)"
setEntry cav/constant/boxProperties periodic "()"
setEntry cav/constant/boxProperties walls "{ xlo { face xMin; } xhi { face xMax; } ylo { face yMin; } yhi { face yMax; } bottom { face zMin; } top { face zMax; U (30 0 0); } }"
removeEntry cav/system/controlDict functions
setEntry cav/system/controlDict endTime 1e-4
rm -rf pcav; cp -r cav pcav
decompose pcav "(1 2 2)"
runCase cav && fail "the serial cavity was not stopped"
runParallel pcav 4 && fail "the parallel cavity was not stopped"
a=$(grep -m1 "Watchdog:" cav/log.lbmDemFoam)
b=$(grep -m1 "Watchdog:" pcav/log.lbmDemFoam | sed 's/^\[[0-9]*\] //')
[ -n "$a" ] && [ "$a" = "$b" ] || fail "parallel watchdog message differs: '$b' against '$a'"
note "ok: watchdog stops the parallel run as the serial one: ${a:0:100}..."
snap=$(sed -n 's|.*is written to "/.*/\([^/]*\)"$|\1|p' cav/log.lbmDemFoam | head -1)
for p in 0 1 2 3
do
    [ -f "pcav/processor$p/$snap/fluid/state" ] || fail "processor$p wrote no last good state at $snap"
done
note "ok: each process wrote its block of the last good state at $snap"

# Refusals: a parallel run's states in a serial run, a serial state in a
# parallel run, the wrong process count, a graph method
runCase p112 && fail "a serial run beside a parallel run's states was accepted"
checkGrep p112/log.lbmDemFoam "parallel run's state .*processor0/.*/fluid/state" "processor states refused in a serial run"
checkGrep p112/log.lbmDemFoam "mpirun -np N lbmDemFoam -parallel" "refusal names the parallel command"
checkGrep p112/log.lbmDemFoam "decomposeState -reconstruct" "refusal names the conversion"
rm -rf bad; mkdir bad; cp -r ser/system ser/constant "ser/${times[1]}" bad/
setEntry bad/system/controlDict startFrom latestTime
decompose bad "(1 1 2)"
runParallel bad 2 && fail "a parallel run from a serial state was accepted"
checkGrep bad/log.lbmDemFoam "serial run's state .*${times[1]}/fluid/state" "serial state refused"
checkGrep bad/log.lbmDemFoam "Convert it first: decomposeState" "refusal names the conversion"
rm -rf "bad/${times[1]}"
decompose bad "(1 1 4)"
runParallel bad 2 && fail "numberOfSubdomains 4 on 2 processes was accepted"
checkGrep bad/log.lbmDemFoam "numberOfSubdomains 4 but the run has 2 processes" "wrong process count refused"
decompose bad "(1 1 2)"
setEntry bad/system/decomposeParDict method scotch
runParallel bad 2 && fail "method scotch was accepted"
checkGrep bad/log.lbmDemFoam "method scotch is not available" "graph method refused"
checkGrep bad/log.lbmDemFoam "decomposeParDict" "refusal names the file"

echo "PASS"
#------------------------------------------------------------------------------
