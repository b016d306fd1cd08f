#!/bin/bash
#------------------------------------------------------------------------------
# The Stokes-limit similarity: the same small point (phi 0.3, 4 D_p box, 6
# cells per D_p, the same packing) run directly at Re_p = 0.1 and mapped
# from Re_sim = 0.3 (eta_f and k_n lowered 3-fold, stresses mapped back)
# gives the same relative viscosity within three combined standard errors
# plus the largest systematic difference measured in doc/study.md (0.5 %);
# the mapped point says so in its row and costs a third of the steps. A
# point denser than the similarity's phiMax is not mapped; a dense point
# with soft plates is refused.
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

echo "PASS"
#------------------------------------------------------------------------------
