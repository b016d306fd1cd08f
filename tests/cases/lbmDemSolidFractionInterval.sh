#!/bin/bash
#------------------------------------------------------------------------------
# solidFractionInterval: the spheres keep the cells of an earlier step's
# geometry, and the DEM reorders its particles in between (at its neighbour
# list builds), so the kept cover must find each sphere by its id. The
# small shear cell (phi 0.3) for 300 lattice steps with the geometry every
# 3 steps, with the particles sorted at every list build (sortInterval 1)
# and never (0): the two runs are the same up to the round-off of the
# contact sums' order (plate stress within 1e-6 of its largest value; the
# same runs with the geometry every step give the round-off's level).
# Forces handed back in the cover's order instead of the particles' made
# them differ by 4e-3 when tried. The log says the geometry is kept, and a
# restart within a kept cover's interval ends bitwise where the
# uninterrupted run does.
#------------------------------------------------------------------------------
. "$LBMDEMFOAM_PROJECT_DIR/tests/cases/caseFunctions"

smallShearCell base packed
latticeSteps base 300

# run <name> <interval> <sortInterval>
run()
{
    rm -rf "$1"; mkdir "$1"; cp -r base/system base/constant base/0 "$1"/
    addEntry "$1/constant/couplingProperties" solidFractionInterval "$2"
    foamDictionary "$1/constant/particlesProperties" -entry sortInterval -set "$3" > /dev/null 2>&1 \
        || addEntry "$1/constant/particlesProperties" sortInterval "$3"
    runCase "$1" || fail "$1: run failed: $(grep -A3 FATAL "$1/log.lbmDemFoam")"
}
run k1sorted 1 1
run k1unsorted 1 0
run k3sorted 3 1
run k3unsorted 3 0
checkGrep k3sorted/log.lbmDemFoam "solid fractions computed every 3 lattice steps" "the log says the geometry is kept"

# maxRel <a> <b>: largest difference of the plate shear stress (total,
# bottom and top: columns 5 and 13) over all steps, against its largest value
maxRel()
{
    paste <(grep -v '^#' "$1/postProcessing/stress/0/stress.dat") \
          <(grep -v '^#' "$2/postProcessing/stress/0/stress.dat") | awk '
        { n = NF/2
          for (c = 5; c <= 13; c += 8) {
              d = $c - $(c + n); if (d < 0) d = -d; if (d > m) m = d
              a = $c < 0 ? -$c : $c; if (a > s) s = a } }
        END { printf "%.3g\n", (s > 0 ? m/s : 1) }'
}
r1=$(maxRel k1sorted k1unsorted)
r3=$(maxRel k3sorted k3unsorted)
note "plate stress, sorted against unsorted: geometry every step $r1, every 3 steps $r3"
checkLess "$r3" 1e-6 "sorted against unsorted particles with the kept geometry"

# The kept geometry is an approximation, not the exact run
rk=$(maxRel k1sorted k3sorted)
awk -v r="$rk" 'BEGIN { exit !(r > 1e-9) }' || fail "every 3 steps equals every step ($rk): the geometry was not kept"
note "ok: every 3 steps differs from every step by $rk of the plate stress"

# A restart within a cover's interval remakes the cover from the centres
# in coupling/state: split at step 100 (the cover of step 100 serves 101
# and 102), the run ends bitwise where the uninterrupted one does
rm -rf w; mkdir w; cp -r k3sorted/system k3sorted/constant base/0 w/
setEntry w/system/controlDict writeInterval 100
runCase w || fail "w: run failed: $(grep -A3 FATAL w/log.lbmDemFoam)"
times=($(foamListTimes -case w -noZero))
[ "${#times[@]}" -eq 3 ] || fail "expected 3 written times, found: ${times[*]}"
rm -rf r; mkdir r; cp -r w/system w/constant w/0 "w/${times[0]}" r/
setEntry r/system/controlDict startFrom latestTime
runCase r || fail "restart failed: $(grep -A3 FATAL r/log.lbmDemFoam)"
for f in fluid/state particles/state particles/contacts coupling/state
do
    cmp -s "w/${times[2]}/$f" "r/${times[2]}/$f" \
        || fail "restart within the interval: ${times[2]}/$f differs from the uninterrupted run"
done
note "ok: restarted at ${times[0]} within a kept cover, bitwise equal at ${times[2]}"

echo "PASS"
#------------------------------------------------------------------------------
