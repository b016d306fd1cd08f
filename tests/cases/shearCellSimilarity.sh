#!/bin/bash
#------------------------------------------------------------------------------
# The Stokes-limit similarity: the same small point (phi 0.3, 4 D_p box, 6
# cells per D_p, the same packing) run directly at Re_p = 0.1 and mapped
# from Re_sim = 0.3 (eta_f and k_n lowered 3-fold, stresses mapped back)
# gives the same relative viscosity within three combined standard errors
# plus the largest systematic difference measured in doc/study.md (0.5 %);
# the mapped point says so in its row and costs a third of the steps. A
# point denser than the similarity's phiMax is not mapped; a dense point
# with soft plates is refused. A point whose flow about the particles the
# lattice does not resolve (Re_p/n above 2.8, run directly) is refused
# with the cells per diameter that would take it; a short inertial point
# samples its particle measures often enough to average them. Frictional
# phi 0.59 above Re_p 8.5 is refused, and soft collisions there warned of,
# and soft contacts (kappa below 3.5e4).
#------------------------------------------------------------------------------
. "$LBMDEMFOAM_PROJECT_DIR/tests/cases/caseFunctions"

bias=0.005

smallShearCell base
d=base/system/shearCellDict
setEntry $d endStrain 1.5
setEntry $d averageFrom 0.5
cat > base/system/sweepDict <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object sweepDict; }
groups
{
    direct  { phi 0.3; gammaDot 351; }
    mapped  { phi 0.3; gammaDot 351; similarity { Re 0.3; } }
}
pointsAtATime   2;
threadsPerPoint 1;
directory       "../sweep";
DICT
shearCellSweep -case base > log.sweep 2>&1 || fail "the sweep failed: $(tail -5 log.sweep)"
t=sweep/results.dat
row() { awk -v g=$1 '/^# group/ { for (i = 2; i <= NF; i++) c[$i] = i - 1; next } !/^#/ && $1 == g { print $c["eta_r"], $c["eta_r_err"], $c["Re_sim"], $c["steps"], $c["status"] }' $t; }
read ed sd rd nd std <<< "$(row direct)"
read em sm rm nm stm <<< "$(row mapped)"
[ "$std" = ok ] && [ "$stm" = ok ] || fail "points not ok: direct $std, mapped $stm"
[ "$rm" = 0.3 ] || fail "the mapped row does not say Re_sim 0.3 ($rm)"
awk -v a=$nd -v b=$nm 'BEGIN { exit !(b < 0.4*a) }' || fail "the mapped point took $nm steps against $nd"
awk -v a=$ed -v sa=$sd -v b=$em -v sb=$sm -v bias=$bias '
    BEGIN {
        tol = 3*sqrt(sa*sa + sb*sb) + bias*a
        printf "    eta_r direct %.4f +- %.4f, mapped %.4f +- %.4f: difference %.4f, tolerance %.4f\n", a, sa, b, sb, b - a, tol
        exit !((b - a)^2 <= tol^2)
    }' || fail "mapped and direct eta_r differ beyond the tolerance"
note "ok: eta_r direct $ed +- $sd ($nd steps), mapped $em +- $sm ($nm steps)"

# Above phiMax (default 0.55) the point runs directly
setEntry $d phi 0.58
setEntry $d contact/wallKnFactor 4
setEntry $d gammaDot 351
setEntry $d lattice/tau auto        # (the tutorial's 0.8 is refused there)
addEntry $d lattice/tauMin 0.506    # (t_c/5.8 at 6 cells per D_p: tau 0.53)
foamDictionary $d -entry similarity -set "{ Re 0.3; }" > /dev/null
(cd base && shearCellSetup > log.dense 2>&1) || fail "shearCellSetup at phi 0.58 failed: $(tail -5 base/log.dense)"
checkGrep base/log.dense "similarity not applied: phi 0.58 is above its phiMax 0.55" "phi 0.58 not mapped"
f=$(foamDictionary base/constant/shearCellValues -entry similarityFactor -value)
checkRange "$f" 1 1 "similarity factor at phi 0.58"

# Frictional phi 0.58 with plates as soft as the spheres is refused before
# anything runs (measured to fail at strain 0.26-0.28), with the entry named
setEntry $d contact/wallKnFactor 1
if (cd base && shearCellSetup > log.softPlates 2>&1)
then
    fail "phi 0.58 with wallKnFactor 1 was accepted"
fi
checkGrep base/log.softPlates "plates only 1 times as stiff as the spheres" "soft plates at phi 0.58 refused"
checkGrep base/log.softPlates "entry 'wallKnFactor'" "the refusal names the entry"

# An inertial point (D_p 8.931 mm in 2.06 Pa s): at 1056 1/s Re_p 47.6,
# 7.9 per cell at 6 cells per D_p, is refused before anything runs
setEntry $d phi 0.3
setEntry $d contact/wallKnFactor 4
setEntry $d Dmax 8.931e-3
setEntry $d mu 2.06
setEntry $d gammaDot 1056
if (cd base && shearCellSetup > log.inertial 2>&1)
then
    fail "Re_p 47.6 at 6 cells per D_p was accepted"
fi
checkGrep base/log.inertial "Re_p/n = 7.9" "Re_p/n 7.9 refused"
checkGrep base/log.inertial "entry 'gammaDot'" "the refusal names the entry"
n=$(sed -n 's/.*Use cellsPerDiameter \([0-9]*\) or more.*/\1/p' base/log.inertial)
[ -n "$n" ] || fail "the refusal names no cellsPerDiameter"
# at 330 1/s (Re_p 14.9, 2.5 per cell) it is accepted; at its 208 lattice
# steps per unit strain it samples C_max, the bulk shear and Z
# more often than every 50 steps, 40 times over the window at least
setEntry $d gammaDot 330
(cd base && shearCellSetup > log.inertial330 2>&1) || fail "Re_p 14.9 at 6 cells per D_p was refused: $(tail -5 base/log.inertial330)"
v=base/constant/shearCellValues
read k s e a <<< "$(for x in sampleInterval stepsPerStrain endTime averageFrom; do foamDictionary $v -entry $x -value; done | tr '\n' ' ')"
awk -v k=$k -v s=$s -v e=$e -v a=$a -v g=330 'BEGIN { w = (e - a)*g*s; printf "    %d steps between samples, %.0f steps in the window\n", k, w; exit !(k < 50 && w/k >= 40) }' \
    || fail "sampleInterval $k at $s steps per unit strain"

# Frictional phi 0.59 at Re_p 14.9 is refused before anything runs
# (measured: stopped at Re_p 9.9 and 14.9 at every stiffness), with the
# rate that would run; at Re_p 7.4 it is accepted; at Re_p 4.5 with k_n a
# quarter of the study's (sqrt(Re_p/kappa) 0.0162) it is warned of
setEntry $d phi 0.59
(cd base && shearCellSetup > log.inertialJammed 2>&1) && fail "phi 0.59 at Re_p 14.9 was accepted"
checkGrep base/log.inertialJammed "near jamming the spheres' inertia runs away" "phi 0.59 at Re_p 14.9 refused"
checkGrep base/log.inertialJammed "entry 'gammaDot'" "the refusal names the entry"
g=$(sed -n 's/.*Use gammaDot <= \([0-9.e+-]*\),.*/\1/p' base/log.inertialJammed)
awk -v g="$g" 'BEGIN { exit !(g > 180 && g < 195) }' || fail "the refusal's gammaDot '$g', not 188 (Re_p 8.5)"
setEntry $d gammaDot 165
(cd base && shearCellSetup > log.inertialJammed165 2>&1) || fail "phi 0.59 at Re_p 7.4 was refused: $(tail -5 base/log.inertialJammed165)"
grep -q "sqrt(Re_p/kappa) = 0.013" base/log.inertialJammed165 || fail "no collision number 0.013 printed at Re_p 7.4: $(grep sqrt base/log.inertialJammed165)"
grep -q "soft contacts for the rate" base/log.inertialJammed165 && fail "phi 0.59 at sqrt(Re_p/kappa) 0.013 warned of"
setEntry $d gammaDot 100
setEntry $d contact/kn 250
(cd base && shearCellSetup > log.softCollisions 2>&1) || fail "phi 0.59 at Re_p 4.5, kn 250 was refused: $(tail -5 base/log.softCollisions)"
checkGrep base/log.softCollisions "sqrt\(Re_p/kappa\) = 0.016" "the collision number at kn 250"
checkGrep base/log.softCollisions "soft contacts for the rate" "phi 0.59 at sqrt(Re_p/kappa) 0.016 warned of"
# and below kappa 3.5e4 near jamming (the stress over the stiffness): at
# kn 250 kappa is 1.7e4, warned of; at the study's kn and 165 1/s, 4.1e4,
# not
checkGrep base/log.softCollisions "with friction and soft contacts: kappa 1709[0-9.]* is below 35000" "phi 0.59 at kappa 1.7e4 warned of"
grep -q "with friction and soft contacts: kappa" base/log.inertialJammed165 \
    && fail "phi 0.59 at kappa $(sed -n 's/^ *kappa *\([0-9.e+]*\).*/\1/p' base/constant/shearCellValues) warned of as soft"
grep -q "with friction and kappa" base/log.inertialJammed165 && fail "phi 0.59 at kappa 4.1e4 warned of as at the edge"
# and at phi 0.60 with kappa in [3.5e4, 1.5e5) (measured: 1 of 3 stopped
# at 6.8e4), with the kn of kappa 2.1e5: the study's kn at 165 1/s
# (kappa 4.1e4) is warned of, at 30 1/s (2.3e5) not
setEntry $d contact/kn 1000
setEntry $d phi 0.6
setEntry $d gammaDot 165
(cd base && shearCellSetup > log.edge165 2>&1) || fail "phi 0.60 at 165 1/s was refused: $(tail -5 base/log.edge165)"
checkGrep base/log.edge165 "phi 0.6 with friction and kappa 4[0-9.]*: measured at phi 0.60" "phi 0.60 at kappa 4.1e4 warned of"
checkGrep base/log.edge165 "A setting that works: contact/kn 5[0-9][0-9][0-9]" "the warning gives the kn of kappa 2.1e5"
setEntry $d gammaDot 30
(cd base && shearCellSetup > log.edge30 2>&1) || fail "phi 0.60 at 30 1/s was refused: $(tail -5 base/log.edge30)"
grep -q "with friction and kappa" base/log.edge30 && fail "phi 0.60 at kappa 2.3e5 warned of"
note "ok: phi 0.60 at kappa 2.3e5 not warned of"

echo "PASS"
#------------------------------------------------------------------------------
