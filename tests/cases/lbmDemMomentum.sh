#!/bin/bash
#------------------------------------------------------------------------------
# Momentum bookkeeping of the coupling: in a periodic box without walls or
# body force, spheres set moving through fluid at rest hand their momentum
# to the fluid; fluid plus particle momentum stays what it was, to
# round-off, over many steps (double precision).
#------------------------------------------------------------------------------
. "$LBMDEMFOAM_PROJECT_DIR/tests/cases/caseFunctions"

copyCase lbmDem/freeSphereShear c
p=c/constant
setEntry $p/boxProperties L "(2.4e-4 2.4e-4 2.4e-4)"
setEntry $p/boxProperties periodic "(x y z)"
removeEntry $p/boxProperties walls
setEntry $p/fluidProperties initialFlow uniform
mkdir -p c/0/particles
cat > c/0/particles/initial <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; location "0/particles"; object initial; }
diameter    4(8e-5 8e-5 7e-5 8e-5);
position    4((6e-5 6e-5 6e-5) (1.8e-4 1.8e-4 6e-5) (6e-5 1.8e-4 1.8e-4) (1.8e-4 6e-5 1.8e-4));
velocity    4((0.02 -0.01 0.005) (-0.015 0.02 0.01) (0.01 0.01 -0.02) (0 -0.01 0.012));
DICT
setEntry c/system/controlDict endTime 3e-4            # 530 steps
setEntry c/system/controlDict writeInterval 3e-4
setEntry c/system/controlDict functions "{ momentum { type momentumBalance; libs (couplingFunctionObjects); writeControl timeStep; writeInterval 10; writePrecision 17; } }"
runCase c || fail "run failed: $(grep -A3 FATAL c/log.lbmDemFoam)"

dat=c/postProcessing/momentum/0/momentum.dat
[ "$(grep -vc '^#' $dat)" -ge 50 ] || fail "too few momentum samples"

# Scale: the initial particle momentum; drift of the total against it
awk '!/^#/ {
        if (!n) { px = $5; py = $6; pz = $7; t0x = $8; t0y = $9; t0z = $10; s = sqrt(px*px + py*py + pz*pz) }
        d = sqrt(($8 - t0x)^2 + ($9 - t0y)^2 + ($10 - t0z)^2)/s
        if (d > m) m = d
        f = sqrt($2^2 + $3^2 + $4^2)/s
        n++
    }
    END { printf "%.3e %.3e\n", m, f }' $dat > result
read drift moved < result
checkRange "$moved" 0.05 10 "momentum handed to the fluid (fraction of the initial)"
checkLess "$drift" 1e-12 "relative drift of fluid + particle momentum"

echo "PASS"
#------------------------------------------------------------------------------
