#!/bin/bash
#------------------------------------------------------------------------------
# lbmDemFoam case test: the particle module against LIGGGHTS on the same
# input (written by createParticles -liggghts):
#  (a) binary collisions, head-on and oblique with friction: rebound
#      velocities and spins agree (same scheme: velocity Verlet, Hooke);
#  (b) a dense dry shear box (511 spheres, phi = 0.55, mu_p = 0.5, plates):
#      mean plate shear stress, normal stress and coordination number agree
#      within their statistical error (blocks after a transient of strain
#      3, two packings per code).
#------------------------------------------------------------------------------
. "$LBMDEMFOAM_PROJECT_DIR/tests/cases/caseFunctions"

command -v liggghts > /dev/null \
    || fail "liggghts not found: run bin/installDependencies (Debian package liggghts)"

ligDict()   # <file> <track ids> <sample> <write>
{
    cat > "$1" <<EOD
FoamFile { version 2.0; format ascii; class dictionary; object ${1##*/}; }
liggghts { track ($2); sampleInterval $3; writeInterval $4; }
EOD
}

#--- (a) binary collisions -----------------------------------------------------

collide()   # <name> <x of sphere 0> <x of sphere 1> <y of sphere 1> <mu>
{
    local c="$1"
    copyCase dem/binaryCollision "$c"
    setEntry "$c/constant/particlesProperties" contactModel/mu "$5"
    setEntry "$c/constant/particlesProperties" contactModel/tangentialDamping 0
    sed -i "s/^position.*/position 2(($2 2.5e-4 2.5e-4) ($3 $4 2.5e-4));/" \
        "$c/0/particles/initial"
    ligDict "$c/system/ligDict" "0 1" 1 100
    createParticles -case "$c" -noPacking -dict system/ligDict -liggghts "$c/liggghts" \
        > "$c/log.createParticles" 2>&1 || fail "createParticles -liggghts ($c)"
    runCase "$c" || fail "lbmDemFoam ($c), see $c/log.lbmDemFoam"
    (cd "$c/liggghts" && liggghts -in in.lmp > log.liggghts 2>&1) \
        || fail "liggghts ($c), see $c/liggghts/log.liggghts"

    # Last line of each track: velocities and spins of both spheres
    local ours lig
    ours=$(grep -v '^#' "$c/postProcessing/track/0/track.dat" | tail -1 \
        | awk '{print $5, $6, $8, $9, $10, $14, $15, $17, $18, $19}')
    lig=$(tail -1 "$c/liggghts/liggghts_track.dat" \
        | awk '{print $5, $6, $8, $9, $10, $14, $15, $17, $18, $19}')
    note "$c ours     (vx vy wx wy wz of both): $ours"
    note "$c LIGGGHTS                         : $lig"
    # Largest difference of velocities and of spins times the radius (m/s)
    echo "$ours $lig" | awk '{ m = 0
        for (i = 1; i <= 10; i++) {
            r = ((i - 1) % 5 >= 2 ? 0.5e-4 : 1)
            d = ($i - $(i + 10))*r; if (d < 0) d = -d; if (d > m) m = d }
        print m }' > "$c/diff"
}

# Head-on, e = 0.5: the same arithmetic, to round-off
collide headOn 4.495e-4 5.505e-4 2.5e-4 0
d=$(cat headOn/diff)
checkLess "$d" 1e-12 "head-on collision: largest velocity difference (m/s)"
e=$(grep -v '^#' headOn/postProcessing/track/0/track.dat | tail -1 | awk '{print ($14 - $5)/0.1}')
checkRange "$e" 0.48 0.52 "head-on restitution (target 0.5, dt = t_c/50)"

# Oblique (offset 0.5 D, touching after 1 um), mu = 0.5: tangential
# history and torques; the codes differ in small ways (lever arm r vs
# r - delta/2, history projection without rescaling in LIGGGHTS): agree to
# 2 % of the approach speed
collide oblique 4.562e-4 5.438e-4 3.0e-4 0.5
d=$(cat oblique/diff)
wz=$(grep -v '^#' oblique/postProcessing/track/0/track.dat | tail -1 | awk '{print ($10 < 0 ? -$10 : $10)*0.5e-4}')
checkRange "$wz" 1e-4 1 "oblique collision: spin omega_z R (m/s) is set by friction"
checkLess "$d" 2e-3 "oblique collision: largest difference of v and omega R (m/s, of 0.1)"

#--- (b) dense shear box ---------------------------------------------------------

# The stress of a small sheared packing fluctuates slowly (block means of
# strain 1.5 vary by a factor two), so the statistical error comes from
# independent runs: four packings (seeds) per code, the mean of each run
# after a transient of strain 3 (40 of the 1000-step means).

runMean()   # <file> <column expression> -> mean after the transient
{
    awk "!/^#/ { n++; if (n > 40) { s += $2; m++ } } END { printf \"%.8g\\n\", s/m }" "$1"
}

meanSem()   # stdin: one value per line -> "mean sem n"
{
    awk '{ s += $1; s2 += $1*$1; n++ }
        END { m = s/n; printf "%.6g %.6g %d\n", m, sqrt((s2/n - m*m)/(n - 1)), n }'
}

A=3.6e-7        # plate area (m^2), 6 x 6 Dmax
for seed in 1 2 3 4
do
    c=shear$seed
    copyCase dem/dryShear "$c"
    cp "$tutorials/dem/dryShear/system/createParticlesDict" "$c/system/"
    p="$c/constant/particlesProperties"
    # One mass-scaled gamma_n (e = 0.7 for a pair of Dmax spheres): the
    # damping LIGGGHTS hooke/stiffness can express for polydisperse spheres
    removeEntry "$p" contactModel/restitution
    foamDictionary "$p" -entry contactModel/gammaN -add 4.086e5 > /dev/null 2>&1 \
        || fail "cannot add gammaN to $p"
    setEntry "$p" contactModel/tangentialDamping 0
    setEntry "$c/system/controlDict" endTime 4e-3      # strain 12
    setEntry "$c/system/controlDict" functions/coordination/executeInterval 10
    setEntry "$c/system/createParticlesDict" seed $seed

    createParticles -case "$c" -liggghts "$c/liggghts" > "$c/log.createParticles" 2>&1 \
        || fail "createParticles ($c)"
    N=$(grep -o '[0-9]* particles, phi' "$c/log.createParticles" | awk '{print $1}')
    runCase "$c" || fail "lbmDemFoam ($c)"
    (cd "$c/liggghts" && liggghts -in in.lmp > log.liggghts 2>&1) || fail "liggghts ($c)"

    # tau = (t_x(bottom) - t_x(top))/2, P = mean normal stress of the plates;
    # LIGGGHTS stores the wall forces on the particles
    ps="$c/postProcessing/plateStress/0/plateStress.dat"
    lp="$c/liggghts/liggghts_plates.dat"
    runMean "$ps" '($2 - $6)/2'                                  >> tau.ours
    runMean "$ps" '($5 + $9)/2'                                  >> P.ours
    runMean "$c/postProcessing/coordination/0/coordination.dat" '$2' >> Z.ours
    runMean "$lp" "(\$5 - \$2)/(2*$A)"                           >> tau.lig
    runMean "$lp" "(\$4 - \$7)/(2*$A)"                           >> P.lig
    runMean "$lp" "\$8/$N"                                       >> Z.lig
    note "seed $seed: lbmDemFoam tau P Z $(tail -1 tau.ours) $(tail -1 P.ours) $(tail -1 Z.ours);" \
        "LIGGGHTS $(tail -1 tau.lig) $(tail -1 P.lig) $(tail -1 Z.lig)"
done

for q in tau P Z
do
    o=$(meanSem < $q.ours)
    l=$(meanSem < $q.lig)
    note "$q: lbmDemFoam $o   LIGGGHTS $l   (mean, standard error, runs)"
    r=$(echo "$o $l" | awk '{ d = $1 - $4; if (d < 0) d = -d; print d/sqrt($2*$2 + $5*$5) }')
    checkLess "$r" 3 "$q: |difference| over its standard error"
done

# The packing is sheared and pressed: both means well above their errors
checkRange "$(meanSem < tau.ours | awk '{print $1/$2}')" 4 1e9 "shear stress / its error (lbmDemFoam)"
checkRange "$(meanSem < tau.lig | awk '{print $1/$2}')" 4 1e9 "shear stress / its error (LIGGGHTS)"
#------------------------------------------------------------------------------
