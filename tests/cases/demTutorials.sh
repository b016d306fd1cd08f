#!/bin/bash
#------------------------------------------------------------------------------
# lbmDemFoam case test: the DEM tutorials run from their Allrun and give
# physical results: the binary collision meets the analytic restitution
# and contact time; the dry shear box is sheared with a plausible friction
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
