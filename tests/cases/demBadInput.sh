#!/bin/bash
#------------------------------------------------------------------------------
# lbmDemFoam case test: bad input to the particle module and to
# createParticles is refused before any step, with a non-zero exit and a
# message that names the file and the key.
#------------------------------------------------------------------------------
. "$LBMDEMFOAM_PROJECT_DIR/tests/cases/caseFunctions"

# expectRefusal <case> <what> <file pattern> <key pattern> [command...]
expectRefusal()
{
    local c="$1" what="$2" file="$3" key="$4"
    shift 4
    local log="$c/log.refusal"
    if [ "$#" -gt 0 ]
    then
        "$@" > "$log" 2>&1 && fail "$what: the run did not stop"
    else
        lbmDemFoam -case "$c" > "$log" 2>&1 && fail "$what: the run did not stop"
    fi
    grep -q "FOAM FATAL" "$log" || fail "$what: no fatal error in $log"
    grep -q "$file" "$log" || fail "$what: the message does not name $file ($log)"
    grep -q "$key" "$log" || fail "$what: the message does not name '$key' ($log)"
    grep -q "^Starting time loop" "$log" && fail "$what: refused only after the start"
    ls -d "$c"/[1-9]* > /dev/null 2>&1 && fail "$what: time directories were written"
    note "ok: $what refused, naming $file and $key"
}

p=constant/particlesProperties

copyCase dem/binaryCollision negKn
setEntry negKn/$p contactModel/kn -1000
expectRefusal negKn "negative stiffness kn" "particlesProperties" "'kn' = -1000"

copyCase dem/binaryCollision e0
setEntry e0/$p contactModel/restitution 0
expectRefusal e0 "restitution 0" "particlesProperties" "'restitution' = 0 is out of range"

copyCase dem/binaryCollision e15
setEntry e15/$p contactModel/restitution 1.5
expectRefusal e15 "restitution 1.5" "particlesProperties" "'restitution' = 1.5 is out of range"

copyCase dem/dryShear eWall
addEntry eWall/$p contactModel/wallContact "{ top { restitution 1.2; } }"
cp "$tutorials/dem/dryShear/system/createParticlesDict" eWall/system/
createParticles -case eWall > /dev/null 2>&1 || fail "createParticles (eWall)"
expectRefusal eWall "wall restitution 1.2" "particlesProperties" "restitution"

copyCase dem/binaryCollision bigDt
foamDictionary bigDt/$p -entry deltaT -add 5e-7 > /dev/null 2>&1
expectRefusal bigDt "deltaT above t_c/10" "particlesProperties" "t_c = "
grep -q "'deltaT'" bigDt/log.refusal || fail "deltaT refusal does not name deltaT"

copyCase dem/binaryCollision model
setEntry model/$p contactModel/type hooke
expectRefusal model "unknown contact model" "particlesProperties" "hertzMindlin"

# A particle overlapping the bottom plate by 20 % of its diameter
copyCase dem/dryShear wall
cp "$tutorials/dem/dryShear/system/createParticlesDict" wall/system/
createParticles -case wall > /dev/null 2>&1 || fail "createParticles (wall)"
awk 'BEGIN { done = 0 }
     /^position/ { inPos = 1 }
     inPos && !done && /^\([-0-9]/ { sub(/ [^ ]*\)$/, " 3e-05)"); done = 1 }
     { print }' wall/0/particles/initial > wall/initial.new
mv wall/initial.new wall/0/particles/initial
expectRefusal wall "particle overlapping a wall at the start" "0/particles/initial" "overlaps wall bottom"
grep -q "'position'" wall/log.refusal || fail "wall overlap refusal does not name the key position"

# Unreachable packings
copyCase dem/dryShear phi
cp "$tutorials/dem/dryShear/system/createParticlesDict" phi/system/
setEntry phi/system/createParticlesDict phi 0.68
setEntry phi/system/createParticlesDict maxIterations 20000
expectRefusal phi "unreachable solid fraction 0.68" "createParticlesDict" "'phi'" \
    createParticles -case phi
grep -q "not reachable" phi/log.refusal || fail "no 'not reachable' in the phi refusal"
[ -f phi/0/particles/initial ] && fail "an unreachable packing wrote a particle file"

setEntry phi/system/createParticlesDict phi 0.8
expectRefusal phi "solid fraction above close packing" "createParticlesDict" "'phi' = 0.8" \
    createParticles -case phi
#------------------------------------------------------------------------------
