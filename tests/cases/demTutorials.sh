#!/bin/bash
#------------------------------------------------------------------------------
# lbmDemFoam case test: the DEM tutorials run from their Allrun and give
# physical results: the binary collision meets the analytic restitution
# and contact time, and two corners of its accuracy map (Allrun-map);
# the dry shear box is sheared with a plausible friction
# coefficient, writes its time series, VTK files and the stress-strain
# plot; Allclean removes what Allrun made.
#------------------------------------------------------------------------------
. "$LBMDEMFOAM_PROJECT_DIR/tests/cases/caseFunctions"

for t in binaryCollision dryShear
do
    rm -rf "$t"
    cp -r "$tutorials/dem/$t" "$t" || fail "cannot copy tutorial $t"
    (cd "$t" && ./Allclean > /dev/null && ./Allrun > log.Allrun 2>&1) \
        || fail "$t/Allrun failed, see $t/log.Allrun"
done

# Binary collision at dt = t_c/50: e within 2 % (phase-dependent first
# order error), t_c within 1 % (tests/unit/testDEM measures both)
e=$(sed -n 's/^Restitution: .*relative error \(.*\)$/\1/p' binaryCollision/log.compare)
tc=$(sed -n 's/^Contact time: .*relative error \(.*\)$/\1/p' binaryCollision/log.compare)
checkRange "$e" -0.02 0.02 "binary collision: relative error of e"
checkRange "$tc" -0.01 0.01 "binary collision: relative error of t_c"
checkGrep binaryCollision/VTK/particles.vtp.series "particles_2.*vtp" "binary collision VTK series"

# Two corners of the DEM map (Allrun-map): undamped (e = 1), the
# integration keeps the kinetic energy to 1e-5 at t_c/100 and to 3e-3 at
# t_c/10 (measured 2e-6 and 1e-3), and the largest overlap is the analytic
# v0 sqrt(m_eff/k) within 1 %
(cd binaryCollision && ./Allrun-map -kn 1000 -steps "10 100" -e 1 > log.map 2>&1) \
    || fail "binaryCollision/Allrun-map failed, see binaryCollision/log.map"
[ "$(grep -vc '^#' binaryCollision/demMap.dat)" = 2 ] || fail "DEM map: not 2 rows in demMap.dat"
checkRange "$(awk '$2 == 100 { print $9 }' binaryCollision/demMap.dat)" 0.99999 1.00001 "DEM map: energy after/before at t_c/100"
checkRange "$(awk '$2 == 10 { print $9 }' binaryCollision/demMap.dat)" 0.997 1.003 "DEM map: energy after/before at t_c/10"
checkRange "$(awk '$2 == 100 { print $8 }' binaryCollision/demMap.dat)" 0.99 1.01 "DEM map: largest overlap over the analytic one"

# Dry shear: tau/P of frictional spheres (mu_p = 0.5) in inertial flow lies
# between the quasi-static ~0.3 and the mu_2 ~ 0.6 of mu(I) rheology
s=dryShear/log.summary
mu=$(sed -n 's/.*tau\/P = \(.*\)$/\1/p' $s)
tau=$(sed -n 's/.*shear stress tau = \([^ ]*\) Pa.*/\1/p' $s)
Z=$(sed -n 's/.*coordination number Z = \([^,]*\),.*/\1/p' $s)
C=$(sed -n 's/.*C_max = \(.*\)$/\1/p' $s)
checkRange "$tau" 1 1e6 "dry shear: mean shear stress (Pa)"
checkRange "$mu" 0.2 0.6 "dry shear: friction coefficient tau/P"
checkRange "$Z" 0.1 12 "dry shear: coordination number"
checkRange "$C" 0.002 1 "dry shear: C_max"
[ -s dryShear/stressStrain.png ] || fail "dry shear: no stressStrain.png"
n=$(grep -c '"name"' dryShear/VTK/particles.vtp.series)
checkRange "$n" 5 5 "dry shear: VTK files in the series"
checkGrep dryShear/log.lbmDemFoam "largest overlap" "dry shear: overlap summary"
grep -q "overlap beyond overlapWarning" dryShear/log.lbmDemFoam \
    && fail "dry shear: overlaps beyond the warning level"

(cd dryShear && ./Allclean > /dev/null)
[ -e dryShear/0 ] && fail "dry shear: Allclean left 0/"
[ -e dryShear/postProcessing ] && fail "dry shear: Allclean left postProcessing/"
note "ok: Allclean removes the results"
#------------------------------------------------------------------------------
