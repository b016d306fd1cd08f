#!/bin/bash
#------------------------------------------------------------------------------
# Refusals of the coupling before the first step, each with the file and key:
# particles below the minimum cells per diameter, tau above the envelope
# with particles, overlapping particles at start, fluid and particle boxes
# or walls that differ, DEM sub-steps above t_c/10, a coupling listed
# before the modules it couples; a zero writeInterval in the controlDict.
#------------------------------------------------------------------------------
. "$LBMDEMFOAM_PROJECT_DIR/tests/cases/caseFunctions"

# refuse <name> <regex> <commands to break a copy of the free-sphere case>
refuse()
{
    local name="$1" regex="$2"
    shift 2
    copyCase lbmDem/freeSphereShear "$name"
    setEntry "$name/system/controlDict" endTime 1e-5
    ( cd "$name" && eval "$@" ) || fail "$name: could not modify the case"
    if runCase "$name"
    then
        fail "$name: the run was not refused"
    fi
    grep -Eq "$regex" "$name/log.lbmDemFoam" \
        || fail "$name: message does not match '$regex': $(grep -A6 'FATAL' "$name/log.lbmDemFoam" | head -8)"
    note "ok: $name refused ($(grep -Em1 "$regex" "$name/log.lbmDemFoam" | sed 's/^ *//' | cut -c1-110))"
}

refuse tooSmall "spans 4 cells of dx.*below minCellsPerDiameter 5" \
    "foamDictionary constant/couplingProperties -entry minCellsPerDiameter -add 5 > /dev/null; \
     foamDictionary constant/fluidProperties -entry dx -set 2e-5 > /dev/null"
grep -q "fluidProperties" tooSmall/log.lbmDemFoam || fail "tooSmall: file not named"

refuse highTau "tau = 1.6 is above 1.5.*with particles" \
    "foamDictionary constant/fluidProperties -entry tau -set 1.6 > /dev/null"

refuse overlap "Particles overlap at the start by up to" \
    "sed -i 's|position    1((2e-4 2e-4 1.6e-4));|position 2((2e-4 2e-4 1.6e-4) (2.7e-4 2e-4 1.6e-4));|; \
             s|diameter    1(8e-5);|diameter 2(8e-5 8e-5);|; s|velocity    1((0 0 0));|velocity 2((0 0 0) (0 0 0));|' 0/particles/initial"
grep -q "couplingProperties" overlap/log.lbmDemFoam || fail "overlap: file not named"

# The box is written once, in constant/boxProperties: a module file that
# still has box entries (a case from before) is refused with the fix
refuse boxInModule "The box \(L, periodic, walls\) is written once per case" \
    "foamDictionary constant/particlesProperties -entry L -add '(4e-4 4e-4 3.3e-4)' > /dev/null"
grep -q "particlesProperties" boxInModule/log.lbmDemFoam || fail "boxInModule: file not named"
grep -q "constant/boxProperties" boxInModule/log.lbmDemFoam || fail "boxInModule: the box file not named"

refuse subCycles "subCycles 2 gives DEM steps of .* above t_c/10" \
    "foamDictionary constant/couplingProperties -entry subCycles -add 2 > /dev/null"
grep -Eq "A value that works: subCycles [0-9]+" subCycles/log.lbmDemFoam || fail "subCycles: no working value"

refuse interval "Entry 'solidFractionInterval' = 0 is out of range: allowed \[1, 1000\]" \
    "foamDictionary constant/couplingProperties -entry solidFractionInterval -add 0 > /dev/null"
grep -q "couplingProperties" interval/log.lbmDemFoam || fail "interval: file not named"

refuse order "The coupling needs the fluid module 'fluid'" \
    "foamDictionary system/controlDict -entry modules -set '{ coupling { libs (LBMDEM); } fluid { libs (LBM); } particles { libs (DEM); } }' > /dev/null"

# A zero writeInterval (writeControl runTime), on which OpenFOAM's Time
# divides: refused with the file, not a floating-point exception
refuse writeIntervalZero "Entry 'writeInterval' = 0 is out of range" \
    "foamDictionary system/controlDict -entry writeControl -set runTime > /dev/null; \
     foamDictionary system/controlDict -entry writeInterval -set 0 > /dev/null"
grep -q "system/controlDict" writeIntervalZero/log.lbmDemFoam || fail "writeIntervalZero: file not named"

echo "PASS"
#------------------------------------------------------------------------------
