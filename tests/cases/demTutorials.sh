#!/bin/bash
#------------------------------------------------------------------------------
# lbmDemFoam case test: the DEM tutorials run from their Allrun and give
# physical results: the binary collision meets the analytic restitution
# and contact time, and two corners of its accuracy map (Allrun-map);
# the dry shear box is sheared with a plausible friction
# coefficient, writes its time series, VTK files and the stress-strain
# plot, serially and with its particles split between 2 processes
# (./Allrun -parallel); Allclean removes what Allrun made.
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

# The same, split between 2 processes (./Allrun -parallel): the trajectories
# part from the serial run's by round-off that grows in the chaotic flow,
# so the means over strain 3-15 agree statistically only. Measured: tau
# 121.0 Pa split against 129.9 serial; 118.8 and 112.2 serial from packing
# seeds 2 and 3. Asserted: within 20 % of the serial run's, tau/P in
# range, the VTK series in the case's VTK/
[ "$(id -u)" -eq 0 ] && export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
rm -rf dryShearParallel
cp -r "$tutorials/dem/dryShear" dryShearParallel
(cd dryShearParallel && ./Allclean > /dev/null && ./Allrun -parallel > log.Allrun 2>&1) \
    || fail "dryShear/Allrun -parallel failed, see dryShearParallel/log.Allrun"
checkGrep dryShearParallel/log.lbmDemFoam "particles are split between the processes" "dry shear, parallel: particles split"
s=dryShearParallel/log.summary
tauP=$(sed -n 's/.*shear stress tau = \([^ ]*\) Pa.*/\1/p' $s)
muP=$(sed -n 's/.*tau\/P = \(.*\)$/\1/p' $s)
checkRange "$(awk -v a="$tauP" -v b="$tau" 'BEGIN { print a/b }')" 0.8 1.2 "dry shear, parallel: tau against the serial run's ($tauP and $tau Pa)"
checkRange "$muP" 0.2 0.6 "dry shear, parallel: friction coefficient tau/P"
n=$(grep -c '"name"' dryShearParallel/VTK/particles.pvtp.series)
checkRange "$n" 5 5 "dry shear, parallel: VTK files in the series"
(cd dryShearParallel && ./Allclean > /dev/null)
ls -d dryShearParallel/processor* > /dev/null 2>&1 && fail "dry shear, parallel: Allclean left processor*/"

(cd dryShear && ./Allclean > /dev/null)
[ -e dryShear/0 ] && fail "dry shear: Allclean left 0/"
[ -e dryShear/postProcessing ] && fail "dry shear: Allclean left postProcessing/"
note "ok: Allclean removes the results"
#------------------------------------------------------------------------------
