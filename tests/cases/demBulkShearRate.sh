#!/bin/bash
#------------------------------------------------------------------------------
# lbmDemFoam case test: the function object bulkShearRate measures the
# shear rate of the particles in the middle of the gap. Spheres that do not
# touch are given the profile u = a (z - H/2) + b in the middle half of the
# gap, two sizes with opposite offsets that cancel in the volume-weighted
# mean, and 50 m/s outside it; without contacts or gravity the velocities
# stay, so the fit must return a/gammaDot and b/|dU| to round-off (a wrong
# selection, weighting or slope is off by orders more). Bad settings are
# refused with the file named.
#------------------------------------------------------------------------------
. "$LBMDEMFOAM_PROJECT_DIR/tests/cases/caseFunctions"

# A DEM-only box of 1 mm, plates at -1 and +1 m/s: gammaDot 2000 1/s
copyCase dem/dryShear c
rm -rf c/0
setEntry c/constant/boxProperties L "(1e-3 1e-3 1e-3)"
setEntry c/constant/boxProperties walls/top/U "(1 0 0)"
addEntry c/constant/boxProperties walls/bottom/U "(-1 0 0)"
setEntry c/constant/particlesProperties writeVTK no
setEntry c/system/controlDict endTime 1e-6
setEntry c/system/controlDict writeControl timeStep
setEntry c/system/controlDict writeInterval 1000
foamDictionary c/system/controlDict -entry functions -set "{}" > /dev/null 2>&1 \
    || fail "cannot clear the function objects"
addEntry c/system/controlDict functions/shear \
    "{ type bulkShearRate; libs (demFunctionObjects); writeControl timeStep; writeInterval 5; log false; }"

# 4 x 4 spheres per layer, 9 layers at z = 0.1 .. 0.9 mm, diameters 0.1
# and 0.08 mm alternating (8 of each per layer); in the middle half the
# large ones carry +0.1 m/s, the small ones -0.1 (1/0.8)^3
a=500; b=0.3
mkdir -p c/0/particles
awk -v a=$a -v b=$b 'BEGIN {
    n = 0
    for (k = 0; k < 9; k++) for (j = 0; j < 4; j++) for (i = 0; i < 4; i++) {
        z = 1e-4*(k + 1); big = (i + j) % 2 == 0
        d[n] = big ? 1e-4 : 8e-5
        p[n] = sprintf("(%.6e %.6e %.6e)", 2.5e-4*(i + 0.5), 2.5e-4*(j + 0.5), z)
        if (z >= 2.5e-4 && z <= 7.5e-4) {
            u = a*(z - 5e-4) + b + (big ? 0.1 : -0.1/0.512); nb++
        } else u = 50
        v[n] = sprintf("(%.12e 0 0)", u)
        n++
    }
    print "FoamFile { version 2.0; format ascii; class dictionary; object initial; }"
    printf "diameter %d(", n; for (m = 0; m < n; m++) printf " %s", d[m]; print ");"
    printf "position %d(", n; for (m = 0; m < n; m++) printf " %s", p[m]; print ");"
    printf "velocity %d(", n; for (m = 0; m < n; m++) printf " %s", v[m]; print ");"
    print nb > "nBulk"
}' > c/0/particles/initial
nBulk=$(cat nBulk)

runCase c || fail "the run failed, see c/log.lbmDemFoam"
dat=c/postProcessing/shear/0/shear.dat
[ -f $dat ] || fail "no $dat"
checkGrep $dat "^# Time.*gammaDot.*gammaDotBulk.*shearRatio.*plugVelocity.*nBulk" "the columns of shear.dat"
last=$(grep -v '^#' $dat | tail -1)
[ -n "$last" ] || fail "no rows in $dat"
set -- $last
checkRange "$2" 1999.999999 2000.000001 "imposed gammaDot (1/s)"
checkRange "$3" 499.99999 500.00001 "gammaDotBulk (1/s) against a = $a"
checkRange "$4" 0.24999999 0.25000001 "shearRatio against a/gammaDot = 0.25"
checkRange "$5" 0.14999999 0.15000001 "plugVelocity against b/|dU| = 0.15"
checkRange "$6" "$nBulk" "$nBulk" "spheres in the middle half"

# One height in the middle (bulkFraction 0.05: the layer at z = H/2
# alone): no slope, so not a number rather than a ratio of 0 (a plug)
rm -rf o && cp -r c o && rm -rf o/postProcessing o/[1-9]*
setEntry o/system/controlDict functions/shear/bulkFraction 0.05
runCase o || fail "the run with bulkFraction 0.05 failed, see o/log.lbmDemFoam"
set -- $(grep -v '^#' o/postProcessing/shear/0/shear.dat | tail -1)
case "$3 $4" in
    *[nN][aA][nN]*[nN][aA][nN]*) note "ok: one height in the middle gives gammaDotBulk $3, shearRatio $4" ;;
    *) fail "one height in the middle: gammaDotBulk $3, shearRatio $4, expected nan" ;;
esac
checkRange "$6" 16 16 "spheres in the middle layer"

# Refusals, before any step
expectRefused()
{
    local what="$1" key="$2"
    runCase r && fail "$what: the run did not stop"
    grep -q "FOAM FATAL" r/log.lbmDemFoam || fail "$what: no fatal error in r/log.lbmDemFoam"
    grep -q "$3" r/log.lbmDemFoam || fail "$what: the message does not name $3"
    grep -q "$key" r/log.lbmDemFoam || fail "$what: the message does not say '$key'"
    ls -d r/[1-9]* > /dev/null 2>&1 && fail "$what: time directories were written"
    note "ok: $what refused, naming $3"
}
rm -rf r && cp -r c r && rm -rf r/postProcessing r/[1-9]*
setEntry r/system/controlDict functions/shear/bulkFraction 0
expectRefused "bulkFraction 0" "'bulkFraction' = 0" controlDict
setEntry r/system/controlDict functions/shear/bulkFraction 0.5
setEntry r/constant/boxProperties walls/bottom/U "(1 0 0)"
expectRefused "plates at the same velocity" "same velocity" boxProperties
