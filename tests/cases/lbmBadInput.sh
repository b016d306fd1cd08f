#!/bin/bash
#------------------------------------------------------------------------------
# Each bad input is refused before the first step: non-zero exit, a message
# that names the file and the key (and what is allowed), and the output of
# an earlier run left untouched.
#------------------------------------------------------------------------------
. "$LBMDEMFOAM_PROJECT_DIR/tests/cases/caseFunctions"

# A good run whose output must survive every refused rerun
copyCase lbm/couette good
setEntry good/system/controlDict endTime 0.0005
setEntry good/system/controlDict writeInterval 0.00025
runCase good || fail "the good run failed"

fingerprint()
{
    (cd "$1" && find . -type f ! -name 'log.*' ! -path './constant/*' ! -path './system/*' \
        -exec md5sum {} + | sort -k2)
}

# refuse <name> <regex of the message> <command to break the case ...>
refuse()
{
    local name="$1" regex="$2"
    shift 2
    rm -rf "$name"
    cp -r good "$name"
    rm -f "$name"/log.*
    ( cd "$name" && eval "$@" ) || fail "$name: could not modify the case"
    fingerprint "$name" > "$name.before"

    if runCase "$name"
    then
        fail "$name: the run was not refused"
    fi
    log="$name/log.lbmDemFoam"
    grep -Eq "$regex" "$log" \
        || fail "$name: message does not match '$regex': $(grep -A6 'FOAM FATAL' "$log" | head -8)"
    fingerprint "$name" > "$name.after"
    cmp -s "$name.before" "$name.after" \
        || fail "$name: earlier output was changed: $(diff "$name.before" "$name.after" | head -5)"
    note "ok: $name refused ($(grep -Em1 "$regex" "$log" | sed 's/^ *//' | cut -c1-100))"
}

props=constant/fluidProperties
box=constant/boxProperties
fileOf='fluidProperties'

refuse unknownCollision "Unknown collision type MRTX" \
    "foamDictionary $props -entry collision -set MRTX > /dev/null"
grep -q "$fileOf" unknownCollision/log.lbmDemFoam || fail "unknownCollision: file not named"

refuse unknownLattice "Entry 'lattice' = D3Q27 is not a valid choice" \
    "foamDictionary $props -entry lattice -set D3Q27 > /dev/null"
grep -Eq "Allowed values: \(D3Q15 D3Q19\)" unknownLattice/log.lbmDemFoam || fail "unknownLattice: valid lattices not listed"
grep -Eq "$fileOf.* line [0-9]+|line [0-9]+.*$fileOf|$fileOf at line" unknownLattice/log.lbmDemFoam \
    || fail "unknownLattice: file and line not named"

refuse unknownPrecision "Entry 'precision' = quad is not a valid choice" \
    "foamDictionary $props -entry precision -set quad > /dev/null"

refuse missingKey "Missing entry 'dx'" \
    "foamDictionary $props -entry dx -remove > /dev/null"
grep -q "$fileOf" missingKey/log.lbmDemFoam || fail "missingKey: file not named"

refuse negativeDensity "Entry 'rho' = -5 is out of range" \
    "foamDictionary $props -entry rho -set -5 > /dev/null"

refuse tauAtHalf "tau 0.5 gives tau = 0.5.*stability limit tau > 0.505" \
    "foamDictionary $props -entry tau -set 0.5 > /dev/null"
grep -Eq "A value that works: tau [0-9.]+" tauAtHalf/log.lbmDemFoam || fail "tauAtHalf: no working value"
grep -Eq "fluidProperties at line [0-9]+" tauAtHalf/log.lbmDemFoam || fail "tauAtHalf: the line of tau not named"

refuse highMach "Ma 0.5 gives a lattice Mach number.*above the limit 0.3" \
    "foamDictionary $props -entry tau -remove > /dev/null; foamDictionary $props -entry Ma -add 0.5 > /dev/null"

refuse twoStepKeys "Give exactly one of 'tau'" \
    "foamDictionary $props -entry deltaT -add 1e-7 > /dev/null"

refuse notWholeCells "is not a whole number of cells" \
    "foamDictionary $box -entry L -set '(8.5e-5 8e-5 1.6e-4)' > /dev/null"

refuse openFace "Face yMin is neither periodic nor a wall" \
    "foamDictionary $box -entry periodic -set '(x)' > /dev/null"

refuse normalWall "moves normal to its face" \
    "foamDictionary $box -entry walls/top/U -set '(0.1 0 0.01)' > /dev/null"

refuse unknownFace "Entry 'face' = zTop is not a valid choice" \
    "foamDictionary $box -entry walls/top/face -set zTop > /dev/null"

refuse badMagic "Entry 'magic' = -0.1 is out of range" \
    "foamDictionary $props -entry collision -set '{ type TRT; magic -0.1; }' > /dev/null"

refuse missingLibrary "Cannot load library libLBMX.so for module fluid" \
    "foamDictionary system/controlDict -entry modules/fluid/libs -set '(LBMX)' > /dev/null"
grep -q "Available libraries" missingLibrary/log.lbmDemFoam || fail "missingLibrary: available libraries not listed"
grep -q "libLBM.so" missingLibrary/log.lbmDemFoam || fail "missingLibrary: libLBM.so not among the listed"

refuse unknownModule "Unknown module type fluidX" \
    "foamDictionary system/controlDict -entry modules/fluid/type -add fluidX > /dev/null"
grep -Eq "Valid module types.*" unknownModule/log.lbmDemFoam || fail "unknownModule: valid types not listed"
grep -A4 "Valid module types" unknownModule/log.lbmDemFoam | grep -q "fluid" || fail "unknownModule: 'fluid' not listed"

refuse noModules "No 'modules' dictionary" \
    "foamDictionary system/controlDict -entry modules -remove > /dev/null"

refuse unknownFunctionObject "Function object wallStress could not be constructed" \
    "foamDictionary system/controlDict -entry functions/wallStress/type -set wallStressX > /dev/null"

refuse missingDictionary "cannot find file|Cannot find file|file.*fluidProperties" \
    "rm $props"

echo "PASS"
#------------------------------------------------------------------------------
