#!/bin/bash
#------------------------------------------------------------------------------
# The dense end of the study: a frictional packing at phi 0.60 (base group,
# 5 D_p box, 8 cells per D_p, gammadot 1056 1/s) runs to strain 1 without a
# watchdog stop, with lubrication off and on, at the lattice the set-up
# chooses (a lattice step of t_c/5.8: tau 0.561). At tau 0.8 (t_c 1.2
# lattice steps) the fluid's density at the contacts strays by up to 0.3
# and the watchdog stops such runs (doc/stability.md): that tau is refused
# before anything runs, with the measurement and a tau that works; so is
# a solid fraction above the densest measured, 0.60, and a slow mapped
# point whose contacts need more cells per diameter (as many as it says).
# With soft contacts (kappa 3.5e4-1.5e5) the chosen tau is at most 0.55,
# and a larger one given is refused.
# With the limit lowered to 0.1 the watchdog lets the contacts' excursions
# pass (transientSteps), logs each and ends bitwise where the run did;
# with transientSteps 0 it stops at the first.
#------------------------------------------------------------------------------
. "$LBMDEMFOAM_PROJECT_DIR/tests/cases/caseFunctions"

copyCase lbmDem/shearCell base
rm -rf base/0
d=base/system/shearCellDict
setEntry $d phi 0.60
setEntry $d box "(5 5 5)"
setEntry $d endStrain 1
setEntry $d averageFrom 0.5
setEntry $d contact/wallKnFactor 4
addEntry $d writeVTK no

# setUp <log> <what>: shearCellSetup on base, into base/<log>, which must
# accept the point; refusedBy <log> <what>: which must refuse it
setUp()
{
    (cd base && shearCellSetup > "$1" 2>&1) \
        || fail "$2 was refused: $(grep -A2 FATAL "base/$1")"
}
refusedBy()
{
    (cd base && shearCellSetup > "$1" 2>&1) && fail "$2 was accepted"
}

# The tutorial's tau 0.8 is refused at phi 0.60, before step 1
refusedBy log.tau08 "phi 0.60 at tau 0.8"
checkGrep base/log.tau08 "longer than t_c/5.8" "tau 0.8 at phi 0.60 refused on the contact time"
checkGrep base/log.tau08 "phi 0.57-0.60 .* by up to 0.20-0.33" "the refusal names the measurement"
checkGrep base/log.tau08 "lower it to 0.5[0-9]+" "the refusal gives a tau that works"
checkGrep base/log.tau08 "entry 'tau'" "the refusal names the entry"

# Denser than measured is refused
setEntry $d phi 0.62
refusedBy log.phi062 "phi 0.62"
checkGrep base/log.phi062 "above 0.6, the densest solid fraction measured" "phi 0.62 refused"

# The plates' grip reaches the particle module: by default the plates'
# contacts have the spheres' friction and no rolling resistance; wallMu and
# wallRollingFriction set them, a negative one is refused with its entry
setEntry $d phi 0.5
setUp log.plates "phi 0.5"
checkRange "$(foamDictionary base/constant/shearCellValues -entry muWall -value)" 0.5 0.5 "the plates' friction by default (mu_p)"
checkRange "$(foamDictionary base/constant/shearCellValues -entry rollingFrictionWall -value)" 0 0 "the plates' rolling resistance by default"
checkGrep base/log.plates "smooth plates at phi 0.5: .* contact \{ wallMu 10; wallRollingFriction 0.5; \}" "the set-up warns of smooth plates at phi 0.5"
addEntry $d contact/wallMu 10
addEntry $d contact/wallRollingFriction 0.5
setUp log.grip "gripping plates"
grep -q "smooth plates" base/log.grip && fail "gripping plates are warned of as smooth"
checkRange "$(foamDictionary base/constant/shearCellValues -entry muWall -value)" 10 10 "the plates' friction given"
checkRange "$(foamDictionary base/constant/shearCellValues -entry rollingFrictionWall -value)" 0.5 0.5 "the plates' rolling resistance given"
checkGrep base/log.grip "plates: k_n x 4, friction 10, rolling resistance 0.5" "the set-up prints the plates"
# With plates that grip the contact time takes 10 lattice steps from phi
# 0.59 (with 5.8 phi 0.59 at 100 1/s and 0.60 at 1056 1/s were stopped),
# 5.8 below
setEntry $d phi 0.59
refusedBy log.grip059tau "tau 0.8 at phi 0.59 with plates that grip"
checkGrep base/log.grip059tau "longer than t_c/10 .*" "tau 0.8 refused at phi 0.59 with grip on t_c/10"
checkGrep base/log.grip059tau "stopped with t_c in 5.8 lattice steps .* and ran with 10" "the refusal names the measurement"
setEntry $d lattice "{ tau auto; tauMin 0.506; }"
setUp log.grip059 "gripping plates at phi 0.59"
checkRange "$(foamDictionary base/constant/shearCellValues -entry tau -value)" 0.535 0.536 "tau at phi 0.59 with plates that grip (t_c/10)"
checkGrep base/log.grip059 "t_c = 10 lattice steps, from phi 0.59 with friction and plates that grip" "phi 0.59 with grip: the set-up says why"
setEntry $d phi 0.58
setUp log.grip058 "gripping plates at phi 0.58"
checkRange "$(foamDictionary base/constant/shearCellValues -entry tau -value)" 0.561 0.562 "tau at phi 0.58 with plates that grip (t_c/5.8)"
checkGrep base/log.grip058 "t_c = 5.8 lattice steps, from phi 0.55 with friction and plates that grip" "phi 0.58 with grip: the set-up says why"
setEntry $d phi 0.5
setEntry $d contact/wallRollingFriction -1
refusedBy log.negRolling "wallRollingFriction -1"
checkGrep base/log.negRolling "'wallRollingFriction' = -1" "the negative rolling resistance refused with its entry"
removeEntry $d contact/wallMu
removeEntry $d contact/wallRollingFriction

# A slow point, mapped, whose contacts would need tau below tauMin: refused
# with the cells per diameter that resolve them, which then work
setEntry $d phi 0.60
setEntry $d gammaDot 10
setEntry $d lattice "{ tau auto; tauMin 0.506; }"
setEntry $d similarity "{ Re 0.3; phiMax 0.6; }"
refusedBy log.slow "phi 0.60 at 10 1/s, 8 cells per D_p,"
checkGrep base/log.slow "gives a lattice step of t_c/5.8" "the slow dense point refused on the contact time"
n=$(sed -n 's/.*use cellsPerDiameter \([0-9]*\) or more.*/\1/p' base/log.slow)
[ -n "$n" ] || fail "the refusal names no cellsPerDiameter: $(grep -A2 FATAL base/log.slow)"
grep -q 'or lattice { tauMin 0.506; }' base/log.slow && fail "the refusal suggests the tauMin already set"
setEntry $d cellsPerDiameter "$n"
setUp log.slowFixed "cellsPerDiameter $n, as the refusal says,"
note "ok: phi 0.60 at 10 1/s refused at 8 cells per D_p, accepted at $n as the message says"
setEntry $d cellsPerDiameter 8

# Soft contacts (the size group's eta_f 2.06 Pa s at 100 1/s, mapped:
# kappa 6.8e4): the set-up keeps tau at 0.55, where such a point ran (at
# 0.595-0.69 it was stopped); a larger tau given (0.65) is refused
setEntry $d gammaDot 100
setEntry $d mu 2.06
setUp log.soft "the soft dense point"
checkRange "$(foamDictionary base/constant/shearCellValues -entry tau -value)" 0.55 0.55 "tau of phi 0.60 at kappa 6.8e4"
checkGrep base/log.soft "soft contacts, kappa in \[35000, 150000\): at most 0.55" "the set-up says why"
setEntry $d lattice/tau 0.65
refusedBy log.softTau "tau 0.65 at kappa 6.8e4"
checkGrep base/log.softTau "^tau 0.65 with soft contacts \(kappa 68371" "tau 0.65 at kappa 6.8e4 refused"
checkGrep base/log.softTau "kappa 6.8e4 at tau 0.595-0.69 was stopped at strain 1.35-1.66" "the refusal names the measurement"
checkGrep base/log.softTau "lower it to 0.55" "the refusal gives the tau that works"
setEntry $d lattice/tau auto
setEntry $d mu 0.0206
setEntry $d gammaDot 1056
removeEntry $d similarity
removeEntry $d lattice/tauMin

# The set-up's own choice
setEntry $d phi 0.60
setEntry $d lattice/tau auto
setUp log.shearCellSetup "phi 0.60"
tau=$(foamDictionary base/constant/shearCellValues -entry tau -value)
checkRange "$tau" 0.561 0.562 "tau at phi 0.60 (t_c/5.8 at the base group)"
checkGrep base/log.shearCellSetup "t_c = 5.8 lattice steps, from phi 0.56 with friction" "the set-up says why"

# High friction jams looser packings: with mu_p 1.0 the contact step from
# phi 0.55 (there tau 0.8 was stopped), not below; with mu_p 0.5 not at 0.55.
# contactStep <phi> <mu_p> yes|no: whether the set-up takes it
contactStep()
{
    local log="log.phi$1mu$2"
    setEntry $d phi "$1"
    setEntry $d contact/mu "$2"
    setUp "$log" "phi $1 with mu_p $2"
    if [ "$3" = yes ]
    then
        checkRange "$(foamDictionary base/constant/shearCellValues -entry tau -value)" 0.561 0.562 "tau at phi $1 with mu_p $2 (t_c/5.8)"
        checkGrep "base/$log" "t_c = 5.8 lattice steps, from phi 0.55 with friction mu_p > 0.5" "phi $1, mu_p $2: the set-up says why"
    else
        checkGrep "base/$log" "dense: at most 0.8 from phi 0.5" "phi $1, mu_p $2: no contact step"
    fi
}
contactStep 0.55 0.5 no
contactStep 0.55 1.0 yes
contactStep 0.54 1.0 no
# Both, mu_p 1.0 between plates that grip: from phi 0.54 (there tau 0.8
# was stopped at 33-330 1/s), not at 0.53
addEntry $d contact/wallMu 10
addEntry $d contact/wallRollingFriction 0.5
setEntry $d phi 0.54
setUp log.phi054mu1grip "phi 0.54 with mu_p 1.0 and plates that grip"
checkRange "$(foamDictionary base/constant/shearCellValues -entry tau -value)" 0.561 0.562 "tau at phi 0.54 with mu_p 1.0 and grip (t_c/5.8)"
checkGrep base/log.phi054mu1grip "t_c = 5.8 lattice steps, from phi 0.54 with friction mu_p > 0.5 and plates that grip" "phi 0.54, mu_p 1.0, grip: the set-up says why"
setEntry $d phi 0.53
setUp log.phi053mu1grip "phi 0.53 with mu_p 1.0 and plates that grip"
checkGrep base/log.phi053mu1grip "dense: at most 0.8 from phi 0.5" "phi 0.53, mu_p 1.0, grip: no contact step"
removeEntry $d contact/wallMu
removeEntry $d contact/wallRollingFriction
setEntry $d contact/mu 0.5
setEntry $d phi 0.60
setUp log.shearCellSetup "phi 0.60"
createParticles -case base > base/log.createParticles 2>&1 || fail "createParticles failed"

for lub in none NguyenLadd
do
    c=lubrication_$lub
    rm -rf $c && cp -r base $c
    [ $lub = none ] || setEntry $c/constant/couplingProperties lubrication "{ type $lub; }"
    runCase $c || fail "phi 0.60, lubrication $lub: the run failed: $(grep -m1 -A3 FATAL $c/log.lbmDemFoam)"
    log=$c/log.lbmDemFoam
    grep -q "Watchdog: density\|FATAL" $log && fail "phi 0.60, lubrication $lub: a watchdog stopped the run"
    checkGrep $log "^Watchdog: [0-9]* tolerated density excursion" "phi 0.60, lubrication $lub: the watchdog's summary"
    last=$(latestTime $c)
    end=$(foamDictionary $c/constant/shearCellValues -entry endTime -value)
    checkRange "$last" "$(awk -v e=$end 'BEGIN { print 0.999*e }')" "$(awk -v e=$end 'BEGIN { print 1.001*e }')" "phi 0.60, lubrication $lub: the last time written (strain 1)"
    # The largest density excursion the progress lines saw
    dev=$(sed -n 's/.*rho\/rho0 \[\([^,]*\), \([^]]*\)\].*/\1 \2/p' $log \
        | awk '{ a = 1 - $1; b = $2 - 1; m = (a > b ? a : b); if (m > mx) mx = m } END { print mx + 0 }')
    checkLess "$dev" 0.2 "phi 0.60, lubrication $lub: largest |rho/rho0 - 1| of the progress lines"
    # A jammed packing: eta_r in the thousands, the plate stress carried by
    # the contacts
    from=$(foamDictionary $c/constant/shearCellValues -entry averageFrom -value)
    eta=$(suspensionScaling -series $c/postProcessing/stress/0/stress.dat -column 18 -from $from | awk '{ print $2 }')
    checkRange "$eta" 100 1e5 "phi 0.60, lubrication $lub: eta_r over strain 0.5-1"
    share=$(grep -v '^#' $c/postProcessing/stress/0/stress.dat | awk -v f=$from '$1 >= f { n++; a += ($2 + $10)/2; b += ($3 + $11)/2 } END { print b/(a + b) }')
    checkRange "$share" 0.5 1 "phi 0.60, lubrication $lub: the contacts' share of the plate shear stress"
done

# The watchdog tells a contact's excursion from a runaway: with the limit
# lowered to 0.1 the contacts' excursions of this run pass it and fall
# back, each logged and the run ends; stopping at the first
# (transientSteps 0) stops it
c=lubrication_none
for mode in tolerant strict
do
    t=watch_$mode
    rm -rf $t && mkdir $t && cp -r $c/system $c/constant $t/ && cp -r base/0 $t/
    steps=2000
    [ $mode = strict ] && steps=0
    echo "watchdog { maxDensityDeviation 0.1; transientSteps $steps; }" >> $t/constant/fluidProperties
    runCase $t
    rc=$?
    log=$t/log.lbmDemFoam
    if [ $mode = tolerant ]
    then
        [ $rc -eq 0 ] || fail "with the limit 0.1 and transientSteps 2000 the run failed: $(grep -m1 -A2 FATAL $log)"
        n=$(grep -c "^Watchdog: a density excursion to .* fell back below 0.1 within" $log)
        [ "$n" -gt 0 ] || fail "no tolerated excursion was logged"
        checkGrep $log "^Watchdog: $n tolerated density excursion.s. beyond 0.1, the largest 0\.[01][0-9]*, the longest" "the summary counts the $n logged"
        note "ok: $n excursions beyond 0.1 tolerated: $(grep '^Watchdog: [0-9]* tolerated' $log)"
        [ "$(latestTime $t)" = "$(latestTime $c)" ] || fail "the tolerant run did not end where the run without excursions did"
        cmp $t/$(latestTime $t)/fluid/state $c/$(latestTime $c)/fluid/state \
            || fail "tolerating excursions changed the run's state"
        note "ok: the end state is bitwise that of the run with the limit 0.2"
    else
        [ $rc -ne 0 ] || fail "with the limit 0.1 and transientSteps 0 the run was not stopped"
        checkGrep $log "Watchdog: density excursion, rho/rho0 in" "transientSteps 0 stops at the first excursion"
    fi
done

echo "PASS"
#------------------------------------------------------------------------------
