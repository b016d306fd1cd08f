#!/bin/bash
#------------------------------------------------------------------------------
# Drag on a sphere in a simple-cubic periodic array (partially saturated
# cells) against Zick & Homsy (1982): the error falls with resolution
# (D = 8, 12, 16 cells) and is within 5 % at D = 16 for phi <= 0.125, with
# TRT and BGK; the hydrodynamic radius the data imply is reported.
#------------------------------------------------------------------------------
. "$LBMDEMFOAM_PROJECT_DIR/tests/cases/caseFunctions"

study="$tutorials/lbmDem/sphereDrag/Allrun-study"
cp -r "$tutorials/lbmDem/sphereDrag" drag
rm -rf drag/study-cases drag/study

drag/Allrun-study -D "8 12 16" -phi "0.064 0.125" -collision TRT -out "$PWD/trt" > log.trt 2>&1 \
    || fail "TRT study failed: $(tail -3 log.trt)"
drag/Allrun-study -D "16" -phi "0.064" -collision BGK -out "$PWD/bgk" > log.bgk 2>&1 \
    || fail "BGK study failed: $(tail -3 log.bgk)"
cat trt/sphereDrag.dat bgk/sphereDrag.dat | grep -v '^#'

# Columns: collision D phi L K K_ZH error ah-a wallTime steps
for phi in 0.0640 0.1250
do
    errs=($(awk -v p=$phi '$1 == "TRT" && $3 == p { e = $7; print (e < 0 ? -e : e) }' trt/sphereDrag.dat))
    [ "${#errs[@]}" -eq 3 ] || fail "expected 3 TRT results at phi $phi"
    awk -v a=${errs[0]} -v b=${errs[1]} -v c=${errs[2]} 'BEGIN { exit !(a > b && b > c) }' \
        || fail "TRT phi $phi: |error| does not fall with D: ${errs[*]}"
    note "ok: TRT phi $phi |error| falls with D: ${errs[*]}"
    checkLess "${errs[2]}" 0.05 "TRT phi $phi |error| at D = 16"
done

bgk=$(awk '$1 == "BGK" { e = $7; print (e < 0 ? -e : e) }' bgk/sphereDrag.dat)
checkLess "$bgk" 0.05 "BGK phi 0.064 |error| at D = 16"

ah=$(awk '$1 == "TRT" && $2 > 15 && $3 == 0.0640 { print $8 }' trt/sphereDrag.dat)
note "hydrodynamic radius at D = 16, phi = 0.064: a_h - a = $ah cells"

echo "PASS"
#------------------------------------------------------------------------------
