#!/bin/bash
#------------------------------------------------------------------------------
# The stability map's tool (tutorials/lbmDem/stabilityMap/Allrun -quick,
# with phi 0 added): every run is classified; Couette flow started from
# rest is steady and exact (wall stress to 1e-9) at each tau and Mach
# number of the quick grid, for TRT and BGK; the shear cell's reference
# point (TRT, tau 0.8, Ma 0.03) is stable with a plausible eta_r; Ma 0.3
# with particles is refused before step 1 with the measured reason; the map
# table, the printed tables and the PNG are written, and a second run
# reuses the finished runs.
#------------------------------------------------------------------------------
. "$LBMDEMFOAM_PROJECT_DIR/tests/cases/caseFunctions"

mkdir -p t/lbmDem t/lbm
cp -r "$tutorials/lbmDem/stabilityMap" "$tutorials/lbmDem/shearCell" t/lbmDem/
cp -r "$tutorials/lbm/couette" t/lbm/
rm -rf t/lbmDem/shearCell/0 t/lbmDem/stabilityMap/map
m=t/lbmDem/stabilityMap
$m/Allrun -quick -phi "0 0.3" > log.map 2>&1 || fail "Allrun failed: $(tail -5 log.map)"
d=$m/map/map.dat
[ -f $d ] || fail "no map.dat"
n=$(grep -vc '^#' $d)
checkRange "$n" 16 16 "runs in the map"
bad=$(awk '!/^#/ && $11 != "stable" && $11 != "unstable" && $11 != "inaccurate" && $11 != "refused"' $d | wc -l)
checkRange "$bad" 0 0 "runs without a class"
e=$(awk '!/^#/ && $1 == 0 { x = $7 - 1; if (x < 0) x = -x; if ($11 != "stable") x = 1; if (x > m) m = x } END { printf "%.3e", m }' $d)
checkLess "$e" 1e-9 "Couette from rest: largest |tau_wall/(mu U/H) - 1| over the quick grid"
read -r cls eta <<< "$(awk '!/^#/ && $1 == 0.3 && $2 == "TRT3/16" && $4 == 0.8 && $5 == 0.03 { print $11, $7 }' $d)"
[ "$cls" = stable ] || fail "the reference point (phi 0.3, TRT, tau 0.8, Ma 0.03) is $cls"
checkRange "$eta" 2.5 3.8 "eta_r of the reference point"
# The guard that follows the map: with particles Ma 0.3 is refused
# before step 1 (every such run of the map was unstable)
r=$(awk '!/^#/ && $1 == 0.3 && $5 == 0.3 && $11 != "refused"' $d | wc -l)
checkRange "$r" 0 0 "phi 0.3 runs at Ma 0.3 not refused"
checkGrep "$(dirname $d)/phi0.3/TRT3_16_double/tau0.8_Ma0.3/log.lbmDemFoam" "above 0.1, the largest accepted with particles" "the refusal's message"
checkGrep $m/log.map "^phi 0.3, BGK, double" "printed table"
[ -s $m/stabilityMap.png ] || fail "no stabilityMap.png"

# Rerun: nothing runs again
touch stamp
$m/Allrun -quick -phi "0 0.3" > log.again 2>&1 || fail "the second Allrun failed"
[ -n "$(find $m/map -name outcome -newer stamp)" ] && fail "finished runs were run again"
note "ok: a second run reuses the finished runs"

echo "PASS"
#------------------------------------------------------------------------------
