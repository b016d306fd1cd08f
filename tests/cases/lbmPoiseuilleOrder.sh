#!/bin/bash
#------------------------------------------------------------------------------
# Plane Poiseuille flow with halfway bounce-back: BGK converges at second
# order with the slip predicted by (16 Lambda - 3)/(3 N^2), Lambda =
# (tau - 1/2)^2; TRT with magic 3/16 is exact at any resolution.
#------------------------------------------------------------------------------
. "$LBMDEMFOAM_PROJECT_DIR/tests/cases/caseFunctions"

H=1.6e-4
compare="$tutorials/lbm/poiseuille/compareExact"

# run <name> <collision> <N>: prints "L2 max" errors
run()
{
    local dx
    dx=$(awk -v H=$H -v N=$3 'BEGIN { printf "%.17g", H/N }')
    copyCase lbm/poiseuille "$1"
    setEntry "$1/constant/fluidProperties" collision "$2"
    setEntry "$1/constant/fluidProperties" dx "$dx"
    setEntry "$1/constant/boxProperties" L "($dx $dx $H)"
    setEntry "$1/constant/fluidProperties" writeVTK no
    setEntry "$1/system/controlDict" writeInterval 0.008
    runCase "$1" || fail "$1 run failed: $(tail -5 "$1/log.lbmDemFoam")"
    "$compare" "$1" | tee "$1/errors" 1>&2
    awk '{ print $6, $9 }' "$1/errors"
}

read bgk8 bgk8max < <(run bgk8 BGK 8)
read bgk16 bgk16max < <(run bgk16 BGK 16)
read bgk32 bgk32max < <(run bgk32 BGK 32)

order1=$(awk -v a=$bgk8 -v b=$bgk16 'BEGIN { print log(a/b)/log(2) }')
order2=$(awk -v a=$bgk16 -v b=$bgk32 'BEGIN { print log(a/b)/log(2) }')
checkRange "$order1" 1.95 2.05 "BGK observed order N 8-16"
checkRange "$order2" 1.95 2.05 "BGK observed order N 16-32"

# Centre-line slip against the analytic halfway bounce-back error
theory=$(awk 'BEGIN { L = (0.8 - 0.5)^2; e = (16*L - 3)/(3*16*16); print (e < 0 ? -e : e) }')
ratio=$(awk -v e=$bgk16max -v t=$theory 'BEGIN { print e/t }')
checkRange "$ratio" 0.97 1.03 "BGK N=16 max error / (16 Lambda - 3)/(3 N^2)"

read trt8 trt8max < <(run trt8 TRT 8)
read trt16 trt16max < <(run trt16 TRT 16)
checkLess "$trt8" 1e-12 "TRT 3/16 L2 error, N = 8"
checkLess "$trt16" 1e-12 "TRT 3/16 L2 error, N = 16"

echo "PASS"
#------------------------------------------------------------------------------
