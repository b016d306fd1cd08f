#!/bin/bash
#------------------------------------------------------------------------------
# suspensionScaling -study on a synthetic results table (known phi_d,
# beta_eta = 1.434, beta_tau = 1.476; writeSyntheticStudy): the three
# result lines of a group in their exact form and last, the true values
# within their intervals, with phi_d from the curvature and (-phiD
# divergence) from the divergence of 1/eta_r below it, each named; the
# tables and figures of every series and of the study written, the series
# of a group split by parameter set, and an unknown -phiD method and a
# table without a needed column refused, the latter with the file and the
# column.
#------------------------------------------------------------------------------
. "$LBMDEMFOAM_PROJECT_DIR/tests/cases/caseFunctions"

tool="$LBMDEMFOAM_PROJECT_DIR/platforms/$WM_OPTIONS/testTools/writeSyntheticStudy"
[ -x "$tool" ] || fail "no $tool (tests/Allwmake)"
"$tool" 1 > results.dat || fail "writeSyntheticStudy failed"

suspensionScaling -study results.dat -group base -output base > log.base 2>&1 \
    || fail "suspensionScaling -study -group base failed: $(tail -5 log.base)"
number='[0-9]+(\.[0-9]+)?(e[-+]?[0-9]+)?'
tail -3 log.base > last3
for name in phi_d beta_eta beta_tau
do
    grep -Eq "^$name $number \[$number, $number\]$" last3 \
        || fail "no line '$name <value> [<low>, <high>]' among the last 3: $(cat last3)"
done
within()    # name true
{
    awk -v n="$1" -v t="$2" '$1 == n { gsub(/[\[\],]/, " "); ok = ($3 <= t && t <= $4) }
        END { exit !ok }' last3 || fail "$1: true $2 not within: $(grep "^$1 " last3)"
    note "$(grep "^$1 " last3) holds $2"
}
within phi_d 0.505
within beta_eta 1.434
within beta_tau 1.476
grep -q "collapse quality" log.base || fail "no collapse quality: $(cat log.base)"
grep -q "C_max at phi_d" log.base || fail "no C_max at phi_d"
grep -q "1 rows of the group not ok" log.base || fail "the skipped row is not reported"

grep -q "^Estimator of phi_d: the curvature's sign change" log.base \
    || fail "the estimator of phi_d is not named: $(grep -A1 '^Estimator' log.base)"
grep -q "^phi_d 0.5.* # from the curvature$" base/base/transition.dat \
    || fail "transition.dat does not name the curvature: $(grep '^phi_d' base/base/transition.dat)"

# phi_d from the divergence of 1/eta_r below it: named, the truth within
suspensionScaling -study results.dat -group base -output div -phiD divergence > log.div 2>&1 \
    || fail "suspensionScaling -phiD divergence failed: $(tail -5 log.div)"
tail -3 log.div > last3
grep -q "^Estimator of phi_d: the divergence of 1/eta_r below it" log.div \
    || fail "the divergence is not named: $(grep -A1 '^Estimator' log.div)"
within phi_d 0.505
within beta_eta 1.434
within beta_tau 1.476
awk '$1 == "phi_d_divergence" && $2 > 0.49 && $2 < 0.52 { ok = 1 } END { exit !ok }' \
    div/base/transition.dat || fail "no phi_d_divergence in transition.dat"
[ "$(grep -v '^#' div/series.dat | awk '{ print $NF }')" = divergence ] \
    || fail "series.dat does not name the divergence"
if suspensionScaling -study results.dat -group base -output div -phiD slope > log.bad 2>&1
then
    fail "-phiD slope was accepted"
fi
grep -q "Unknown -phiD method 'slope': use automatic" log.bad \
    || fail "the refusal of -phiD slope does not list the methods: $(grep -A2 FATAL log.bad)"

for f in flowCurves herschelBulkley herschelBulkleyCurves curvature curvatureFits \
    transition exponents collapse collapse-master clusters divergence
do
    [ -s "base/base/$f.dat" ] || fail "no base/base/$f.dat"
done

# All groups: five series, the study's tables
suspensionScaling -study results.dat > log.study 2>&1 \
    || fail "suspensionScaling -study failed: $(tail -5 log.study)"
[ "$(grep -c '^phi_d ' log.study)" -eq 5 ] || fail "not 5 series: $(grep '^Series' log.study)"
grep -q "^Series friction-mu_p0.25 " log.study || fail "friction not split by mu_p"
grep -q "^Series size-D_p0.0008931 " log.study || fail "size not split by D_p"
for f in series.dat collapseAll.dat size-collapse.dat
do
    [ -s "analysis/$f" ] || fail "no analysis/$f"
done
[ "$(grep -vc '^#' analysis/series.dat)" -eq 5 ] || fail "series.dat: not 5 lines"

if command -v gnuplot > /dev/null
then
    for f in stress viscosity inverseViscosity curvature divergence exponents collapse clusters
    do
        [ -s "analysis/base/$f.png" ] || fail "no analysis/base/$f.png"
    done
    for f in collapseAll size-collapse phiD
    do
        [ -s "analysis/$f.png" ] || fail "no analysis/$f.png"
    done
    note "figures written"
else
    grep -q "gnuplot not found" log.study || fail "no word about the missing gnuplot"
fi

# The points whose middle hardly shears (shearRatio < 0.5) are counted
# and named, those without a value (nan: run before the column existed,
# or no slope; -nan as C++ streams may write it) left out; a table
# without the column has no such line
grep -q "^Shear in the middle" log.base && fail "a shear line without a shearRatio column"
awk 'NR == 1 { print $0 " shearRatio"; next } /^#/ { print; next }
     { r = ($1 == "base" && $3 > 0.56) ? 0.1 : 1
       if ($1 == "base" && done < 2 && $3 < 0.3) { r = done ? "-nan" : "nan"; done++ }
       print $0 " " r }' results.dat > shear.dat
plugs=$(awk '$1 == "base" && $NF == "ok" && $3 > 0.56' results.dat | wc -l)
measured=$(( $(awk '$1 == "base" && $NF == "ok"' results.dat | wc -l) - 2 ))
[ "$plugs" -gt 0 ] || fail "the synthetic table has no base point above phi 0.56"
suspensionScaling -study shear.dat -group base -output shear > log.shear 2>&1 \
    || fail "suspensionScaling on the table with shearRatio failed: $(tail -5 log.shear)"
checkGrep log.shear "^Shear in the middle half of the gap .* below 0.5 of the plates' rate at $plugs of $measured points: phi 0\.5[6-9]" \
    "the plug points counted ($plugs of $measured) and named"
cmp <(tail -3 log.base) <(tail -3 log.shear) > /dev/null \
    || fail "the shearRatio column changed the results: $(tail -3 log.shear)"
awk '!/^#/ && NF && $NF == 0.1 { n++ } END { exit !(n == '"$plugs"') }' shear/base/flowCurves.dat \
    || fail "flowCurves.dat does not carry the shearRatio column"

# A table without eta_r_err is refused, naming the file and the column
awk 'NR == 1 { $10 = "eta_r_error" } { print }' results.dat > bad.dat
if suspensionScaling -study bad.dat > log.bad 2>&1
then
    fail "a table without eta_r_err was accepted"
fi
grep -q "bad.dat" log.bad && grep -q "'eta_r_err'" log.bad \
    || fail "the refusal does not name the file and the column: $(grep -A3 FATAL log.bad)"
note "ok: $(grep -m1 "eta_r_err" log.bad | cut -c1-100)"
exit 0
#------------------------------------------------------------------------------
