#!/bin/bash
#------------------------------------------------------------------------------
# The sweep runner on a tiny sweep (2 x 2 points of a few hundred steps, a
# refused point, a longer one): the results table has its columns and a row
# per point, the refused point is reported with its reason while the others
# finish, the most expensive point starts first, a sweep killed while a
# point runs resumes (the finished points kept, the killed one rerun) and
# ends with every good point done; more packings of a group's points join
# its directory, and points made twice are refused.
#------------------------------------------------------------------------------
. "$LBMDEMFOAM_PROJECT_DIR/tests/cases/caseFunctions"

smallShearCell base
d=base/system/shearCellDict
setEntry $d endStrain 0.25
setEntry $d averageFrom 0
cat > base/system/sweepDict <<'DICT'
FoamFile { version 2.0; format ascii; class dictionary; object sweepDict; }
groups
{
    tiny    { phi (0.1 0.2); gammaDot (528 1056); }
    bad     { phi 0.1; gammaDot 1e7; }          // Re_p/n 475, far above 2.8
    slow    { phi 0.1; gammaDot 1056; endStrain 60; }  // outlasts the tiny ones
}
pointsAtATime   2;
threadsPerPoint 1;
directory       "../sweep";
DICT

# Killed (SIGKILL of the runner and its points) while the slow point runs,
# once the tiny ones have run beside it
setsid shearCellSweep -case base > log.first 2>&1 &
runner=$!
for i in $(seq 1 600)
do
    [ "$(ls sweep/tiny/*/result 2>/dev/null | wc -l)" -eq 4 ] && break
    [ -f sweep/slow/phi0.1_gd1056/result ] && break
    sleep 0.2
done
[ -f sweep/slow/phi0.1_gd1056/running ] || fail "the slow point was not running when the tiny ones were done: $(tail -5 log.first)"
[ "$(head -1 sweep/jobs.txt)" = "shearCellRunPoint -threads 1 -keepTimes last $PWD/sweep/slow/phi0.1_gd1056" ] \
    || fail "the most expensive point is not the first job: $(head -1 sweep/jobs.txt)"
points=$(cat sweep/runner.pgid)
kill -KILL -- -"$runner" -"$points" 2>/dev/null
wait "$runner" 2>/dev/null
sleep 1
done=$(ls sweep/tiny/*/result 2>/dev/null | wc -l)
[ "$done" -eq 4 ] || fail "expected the 4 tiny points done before the slow one, found $done"
[ -f sweep/slow/phi0.1_gd1056/result ] && fail "the killed point has a result"
note "ok: killed while the slow point ran, $done points done"

# Resumed: the done points are skipped, the killed one rerun to its end
touch stamp
shearCellSweep -case base > log.resume 2>&1
status=$?
[ "$status" -eq 1 ] || fail "the resumed sweep should end 1 (a refused point), ended $status: $(tail -5 log.resume)"
for p in sweep/tiny/*/
do
    [ "$p/result" -nt stamp ] && fail "done point $p was rerun"
done
[ -f sweep/slow/phi0.1_gd1056/result ] \
    || fail "the killed point did not finish on resume (its status: $(cat sweep/slow/phi0.1_gd1056/status 2>/dev/null)): $(tail -5 log.resume)"
note "ok: resumed, done points kept, the killed point finished"

# A finished point keeps its start time and its last time only (the tiny
# points wrote four); the killed one, too, after its restart
for p in sweep/tiny/phi0.1_gd528 sweep/slow/phi0.1_gd1056
do
    times=$(foamListTimes -withZero -case $p 2>/dev/null | tr '\n' ' ')
    [ "$(echo $times | wc -w)" -eq 2 ] && [ "${times%% *}" = 0 ] \
        || fail "$p should keep 0 and its last time, keeps: $times"
    [ -f "$p/$(echo $times | awk '{ print $2 }')/uniform/complete" ] \
        || fail "$p: its last time $(echo $times | awk '{ print $2 }') is not complete"
done
msg=$(shearCellRunPoint -keepTimes some sweep/tiny/phi0.1_gd528 2>&1) && fail "-keepTimes some was accepted"
echo "$msg" | grep -q "keepTimes takes last or all, not 'some'" || fail "the message for -keepTimes some: $msg"
note "ok: the finished points keep 0 and their last time ($times)"

# The table: the header's columns, one row per point, the refused point
# with its reason
t=sweep/results.dat
[ -f $t ] || fail "no results table"
head -1 $t | grep -q "^# group point phi gammaDot Dmax mu muP seed eta_r eta_r_err tau tau_err P mu_e I_v C_max Z shearRatio strain steady Re_p kappa Re_sim tauLB steps wallTime status$" \
    || fail "the table's columns: $(head -1 $t)"
ncol=$(head -1 $t | wc -w); ncol=$((ncol - 1))
awk -v n=$ncol '!/^#/ && NF != n { bad = 1 } END { exit bad }' $t || fail "rows without $ncol columns"
[ "$(grep -vc '^#' $t)" -eq 6 ] || fail "expected 6 rows, found $(grep -vc '^#' $t)"
[ "$(grep -c ' ok$' $t)" -eq 5 ] || fail "expected 5 ok rows"
grep -E '^bad .* refused:Re_p_n_=_475' $t > /dev/null || fail "the refused point's reason: $(grep '^bad' $t)"
grep '^bad ' $t | awk '{ exit !($3 == 0.1 && $4 == 1e+07 && $5 > 0 && $8 == 1) }' \
    || fail "the refused point's row should keep its phi 0.1, gammaDot 1e7, Dmax and seed 1: $(grep '^bad' $t)"
awk '!/^#/ && $NF == "ok" && !($9 > 1 && $9 < 3 && $8 == 1) { bad = 1 } END { exit bad }' $t \
    || fail "an ok row without a plausible eta_r or packing 1: $(grep ' ok$' $t | head -2)"
note "ok: 6 rows of $ncol columns, 5 ok, the refused one says why ($(grep '^bad' $t | awk '{ print $NF }' | cut -c1-60))"

# Re-averaged over a strain window: the slow point (strain 60) as if it had
# ended at strain 20 and averaged from 10, its eta_r the mean of the plate
# series over that window (of its first 10 blocks' samples, as the
# tables' means are),
# its wall time scaled by 20/60; the tiny points (strain 0.25) end before
# the window. (The whole run's series, point.series, joins the restarts of
# the killed point; the window is cut from it here.)
cp $t results.beforeWindow
shearCellSweep -case base -collect -window 10 20 > log.window 2>&1 \
    || fail "the windowed collection failed: $(tail -3 log.window)"
w=sweep/results.window10-20.dat
[ -f $w ] || fail "no $w: $(tail -3 log.window)"
[ "$(head -1 $w)" = "$(head -1 $t)" ] || fail "the windowed table's columns: $(head -1 $w)"
slow=$(grep '^slow ' $w)
full=$(grep '^slow ' $t)
expectEta=$(awk -v a=$(awk 'BEGIN { printf "%.10g", 10/1056*(1 - 1e-6) }') -v b=$(awk 'BEGIN { print 20/1056*(1 + 1e-9) }') \
        '$1 >= a && $1 <= b { v[n++] = $4 }
         END { m = 10*int(n/10); for (i = 0; i < m; i++) s += v[i]; printf "%.10g %d", s/m, m }' \
        sweep/slow/phi0.1_gd1056/point.series)
echo "$slow" | awk -v e="${expectEta% *}" -v f="$full" '
    { split(f, F)
      d = $9 - e; if (d < 0) d = -d
      if (d > 1e-6*e) { print "eta_r " $9 " not the window mean " e; exit 1 }
      if ($19 != 20) { print "strain " $19 " not 20"; exit 1 }
      r = $26 - F[26]/3; if (r < -0.051 || r > 0.051) { print "wall time " $26 " not 20/60 of " F[26]; exit 1 }
      if ($9 == F[9]) { print "eta_r the same as over the whole run"; exit 1 }
      if ($NF != "ok") { print "status " $NF; exit 1 } }' > log.windowCheck \
    || fail "the windowed row of the slow point: $(cat log.windowCheck): $slow"
[ "$(grep -c ' window_beyond_run$' $w)" -eq 4 ] \
    || fail "the 4 tiny points should end before the window: $(grep '^tiny' $w | awk '{ print $2, $19, $NF }' | tr '\n' ' ')"
cmp -s results.beforeWindow $t || fail "the windowed collection changed results.dat"
shearCellSweep -case base -group tiny -collect > log.collectTiny 2>&1 \
    || fail "-group tiny -collect failed: $(tail -3 log.collectTiny)"
[ "$(grep -vc '^#' sweep/results.tiny.dat)" -eq 4 ] && [ "$(grep -c '^tiny .* ok$' sweep/results.tiny.dat)" -eq 4 ] \
    || fail "sweep/results.tiny.dat should hold the 4 tiny rows: $(cat sweep/results.tiny.dat 2>&1 | head -6)"
cmp -s results.beforeWindow $t || fail "-group tiny -collect changed results.dat"
msg=$(shearCellSweep -case base -collect -window 20 10 2>&1) && fail "a window from 20 to 10 was accepted"
echo "$msg" | grep -q "two strains with 0 <= from < to (got '20' '10')" || fail "the message for a bad window: $msg"
msg=$(shearCellSweep -case base -window 1 2 2>&1) && fail "-window without -collect was accepted"
echo "$msg" | grep -q -- "-window goes with -collect" || fail "the message for -window alone: $msg"
note "ok: re-averaged over strain 10-20: eta_r ${slow:+$(echo $slow | awk '{ print $9 }')} (the window's mean of ${expectEta#* } samples; whole run $(echo $full | awk '{ print $9 }')), wall time scaled, the short points beyond the run"

# Stopped from elsewhere as Ctrl-C does (SIGTERM to the runner): the running
# point writes its state, the points not yet started do not start
sed -e 's/^directory .*/directory "..\/sweep2";/' \
    -e 's/^    tiny .*$/    tiny    { phi (0.1 0.2 0.3); gammaDot 1056; endStrain 6; }/' \
    -e '/^    bad /d' -e '/^    slow /d' -e 's/^pointsAtATime .*/pointsAtATime   1;/' \
    base/system/sweepDict > base/system/sweepDict2
setsid shearCellSweep -case base -dict base/system/sweepDict2 > log.stop 2>&1 &
runner=$!
for i in $(seq 1 600)
do
    [ -f sweep2/runner.pid ] && ls sweep2/tiny/*/running > /dev/null 2>&1 \
        && grep -qs '^Step' sweep2/tiny/*/log.lbmDemFoam && break
    kill -0 $runner 2> /dev/null || fail "the sweep ended before it was stopped: $(tail -3 log.stop)"
    sleep 0.5
done
kill -TERM "$(cat sweep2/runner.pid)"
for i in $(seq 1 120); do kill -0 $runner 2> /dev/null || break; sleep 0.5; done
kill -0 $runner 2> /dev/null && fail "the sweep did not stop within 60 s of SIGTERM"
wait $runner
status=$?
[ $status -eq 130 ] || fail "the stopped sweep ended $status, not 130: $(tail -3 log.stop)"
started=$(ls sweep2/tiny/*/log.lbmDemFoam 2> /dev/null | wc -l)
[ "$started" -eq 1 ] || fail "$started points started, expected only the one running when stopped"
find sweep2/tiny -mindepth 2 -maxdepth 2 -name '[0-9]*' ! -name 0 | grep -q . \
    || fail "the stopped point wrote no state"
note "ok: stopped by SIGTERM to the runner: the running point wrote its state, the other 2 did not start"

# -status reads a sweep's progress without running it: the stopped point,
# marked running again, is as far as its log's last step (its time over
# its end time), the others wait. After a restart the log's own
# percentage is of the run since the restart: a step at half the end time
# logged as 7 % is at 50 %
d=$(dirname "$(ls sweep2/tiny/*/log.lbmDemFoam)")
p=${d#sweep2/}
endT=$(awk '$1 == "endTime" { print $2 + 0 }' "$d/constant/shearCellValues")
set -- $(grep '^Step [0-9]*  *t = ' "$d/log.lbmDemFoam" | tail -1)
expectPc=$(awk -v t="$5" -v e="$endT" 'BEGIN { printf "%.3g", 100*t/e }')
date +%s > "$d/running"
status=$(shearCellSweep -case base -dict base/system/sweepDict2 -status 2>&1) \
    || fail "-status failed: $status"
echo "$status" | grep -q "0 done, 1 running, 0 failed, 2 waiting of 3" \
    || fail "the -status line: $status"
echo "$status" | grep -q "$p: $expectPc% after 0 min" \
    || fail "the stopped point's progress should be $expectPc % (its last step at t = $5 of $endT s): $status"
echo "Step 1  t = $(awk -v e="$endT" 'BEGIN { print e/2 }') s  (7%)  elapsed 1 s  left 1 s  (1 steps)" >> "$d/log.lbmDemFoam"
status=$(shearCellSweep -case base -dict base/system/sweepDict2 -status 2>&1)
rm -f "$d/running"
echo "$status" | grep -q "$p: 50% after 0 min" \
    || fail "a restarted point's progress should be 50 % (half its end time), not its run's 7 %: $status"
note "ok: -status: 1 running at $expectPc % (and at 50 % for a restart's step logged as 7 %), 2 waiting"

# Rows of another sweep's table imported into a new sweep directory: the
# finished points are taken with their rows and not run, a row whose axes
# differ from its point's is not taken (that point runs), the refused and
# other groups' rows are counted; a table of other columns is refused
sed -e 's/^directory .*/directory "..\/sweep4";/' base/system/sweepDict > base/system/sweepDict4
awk '$1 == "tiny" && $2 == "phi0.2_gd1056" { $3 = 0.25 } 1' $t > other.dat
shearCellSweep -case base -dict base/system/sweepDict4 -group tiny -import other.dat > log.import 2>&1 \
    || fail "the sweep with -import failed: $(tail -3 log.import)"
grep -q "^Imported 3 finished points from $PWD/other.dat (0 done here already or imported before, 0 rows not finished there, 1 with other axes, 2 of points not in this sweep)" log.import \
    || fail "the import's count: $(grep -i import log.import)"
shearCellSweep -case base -dict base/system/sweepDict4 -group tiny -import other.dat -collect > log.importAgain 2>&1
grep -q "^Imported 0 finished points .* (4 done here already or imported before, 0 rows not finished there, 0 with other axes, 2 of points" log.importAgain \
    || fail "the second import's count: $(grep -i import log.importAgain)"
grep -q "tiny/phi0.2_gd1056 not taken: its row has phi gammaDot Dmax mu muP seed = 0.25 1056 " log.import \
    || fail "the row with other axes was not reported: $(grep -i 'not taken' log.import)"
for p in phi0.1_gd528 phi0.1_gd1056 phi0.2_gd528
do
    [ -f sweep4/tiny/$p/imported ] && [ ! -f sweep4/tiny/$p/log.lbmDemFoam ] \
        || fail "sweep4/tiny/$p should be imported, not run"
    [ "$(grep "^tiny $p " sweep4/results.tiny.dat)" = "$(grep "^tiny $p " $t)" ] \
        || fail "the imported row of $p differs from the table's: $(grep "^tiny $p " sweep4/results.tiny.dat)"
done
[ -f sweep4/tiny/phi0.2_gd1056/log.lbmDemFoam ] && [ ! -f sweep4/tiny/phi0.2_gd1056/imported ] \
    || fail "the point whose row had other axes should have run"
[ "$(grep '^tiny phi0.2_gd1056 ' sweep4/results.tiny.dat | cut -d' ' -f1-25)" = "$(grep '^tiny phi0.2_gd1056 ' $t | cut -d' ' -f1-25)" ] \
    || fail "the point run again does not give the first sweep's row: $(grep '^tiny phi0.2_gd1056 ' sweep4/results.tiny.dat)"
shearCellSweep -case base -dict base/system/sweepDict4 -group tiny -collect -window 0 0.25 > log.importWindow 2>&1 \
    || fail "-collect -window of the imported sweep failed: $(tail -3 log.importWindow)"
[ "$(grep -c ' imported_no_series$' sweep4/results.tiny.window0-0.25.dat)" -eq 3 ] \
    || fail "the 3 imported points should be imported_no_series in a window: $(awk '{ print $2, $NF }' sweep4/results.tiny.window0-0.25.dat | tr '\n' ' ')"
awk '!/^#/ { sub(/ [^ ]*$/, "") } 1' $t > short.dat
msg=$(shearCellSweep -case base -dict base/system/sweepDict4 -import short.dat -collect 2>&1) \
    && fail "a table of other columns was imported"
echo "$msg" | grep -q "a row of 26 columns, not the 27 of the table" || fail "the message for a table of other columns: $msg"
note "ok: -import took 3 finished rows (not run, rows unchanged), refused 1 with other axes (run again: the same row), counted 2 of other groups; a table of 26 columns refused"

# The same point in two groups runs once: 'again' repeats a tiny point
# (done in the first sweep: its row is taken at once), 'twice' repeats
# another in a new directory (run once, its twin takes the row after the
# run), 'longer' differs from it in a group entry (endStrain) and runs
sed -e 's/^directory .*/directory "..\/sweep";/' -e '/^    bad /d' -e '/^    slow /d' \
    -e 's/^    tiny .*$/&\n    again   { phi 0.1; gammaDot 1056; }/' base/system/sweepDict > base/system/sweepDict5
shearCellSweep -case base -dict base/system/sweepDict5 -group again > log.again 2>&1 \
    || fail "the sweep of a done point's twin failed: $(tail -3 log.again)"
grep -q "^1 points are the same point as another" log.again || fail "the twin was not reported: $(head -3 log.again)"
[ "$(cat sweep/again/phi0.1_gd1056/sameAs 2>/dev/null)" = tiny/phi0.1_gd1056 ] && [ ! -f sweep/again/phi0.1_gd1056/log.lbmDemFoam ] \
    || fail "again/phi0.1_gd1056 should take tiny/phi0.1_gd1056's row, not run"
[ "$(grep '^again ' sweep/results.again.dat | cut -d' ' -f3-)" = "$(grep '^tiny phi0.1_gd1056 ' $t | cut -d' ' -f3-)" ] \
    || fail "the twin's row is not its point's: $(grep '^again ' sweep/results.again.dat)"
sed -e 's/^directory .*/directory "..\/sweep7";/' base/system/sweepDict5 > base/system/sweepDict7
shearCellSweep -case base -dict base/system/sweepDict7 -group again -import $t > log.importTwin 2>&1 \
    || fail "the import of a twin's row failed: $(tail -3 log.importTwin)"
grep -q "^Imported 1 finished points .* 5 of points not in this sweep)" log.importTwin \
    && grep -q "(the row of tiny/phi0.1_gd1056, the same point)" sweep7/again/phi0.1_gd1056/imported \
    && [ "$(grep '^again ' sweep7/results.again.dat | cut -d' ' -f3-)" = "$(grep '^tiny phi0.1_gd1056 ' $t | cut -d' ' -f3-)" ] \
    || fail "again/phi0.1_gd1056 should be imported from the row of tiny/phi0.1_gd1056: $(grep -i import log.importTwin)"
sed -e 's/^directory .*/directory "..\/sweep5";/' -e '/^    bad /d' -e '/^    slow /d' \
    -e 's/^    tiny .*$/    first   { phi 0.1; gammaDot 1056; }\n    twice   { phi 0.1; gammaDot 1056; }\n    longer  { phi 0.1; gammaDot 1056; endStrain 0.3; }/' \
    base/system/sweepDict > base/system/sweepDict6
shearCellSweep -case base -dict base/system/sweepDict6 > log.twice 2>&1 \
    || fail "the sweep with a twin failed: $(tail -3 log.twice)"
grep -q "^Sweep of 2 points" log.twice || fail "2 points should run (first and longer): $(grep '^Sweep' log.twice)"
[ -f sweep5/first/phi0.1_gd1056/log.lbmDemFoam ] && [ -f sweep5/longer/phi0.1_gd1056/log.lbmDemFoam ] \
    && [ ! -f sweep5/twice/phi0.1_gd1056/log.lbmDemFoam ] \
    || fail "first and longer should run, twice not"
[ "$(grep '^twice ' sweep5/results.dat | cut -d' ' -f3-)" = "$(grep '^first ' sweep5/results.dat | cut -d' ' -f3-)" ] \
    && [ "$(grep -c ' ok$' sweep5/results.dat)" -eq 3 ] \
    || fail "twice should have first's row: $(cat sweep5/results.dat)"
grep '^longer ' sweep5/results.dat | awk '{ exit !($19 > 0.29) }' || fail "longer did not run to its own strain: $(grep '^longer ' sweep5/results.dat)"
note "ok: a point made by two groups runs once (a done one's twin takes its row at once, a new one's after the run, an imported one's from its row in the table); a group entry that differs makes another point"

# More packings of some points of a group, in its directory; two groups
# that make the same point, or a group part of none, are refused
sed -e 's/^directory .*/directory "..\/sweep3";/' -e '/^    bad /d' -e '/^    slow /d' \
    -e 's/^    tiny .*$/&\n    more    { $tiny; partOf tiny; phi 0.2; seed (2 3); }/' \
    base/system/sweepDict > base/system/sweepDict3
list=$(shearCellSweep -case base -dict base/system/sweepDict3 -list 2>&1) \
    || fail "the sweep with packings was refused: $list"
expected="tiny/phi0.1_gd528 tiny/phi0.1_gd1056 tiny/phi0.2_gd528 tiny/phi0.2_gd1056 tiny/phi0.2_gd528_seed2 tiny/phi0.2_gd528_seed3 tiny/phi0.2_gd1056_seed2 tiny/phi0.2_gd1056_seed3"
[ "$(echo $list)" = "$expected" ] || fail "the points with packings: $(echo $list)"
grep -q '^seed *3;' sweep3/tiny/phi0.2_gd1056_seed3/system/shearCellDict \
    || fail "packing 3 does not have seed 3"
grep -q 'partOf' sweep3/tiny/phi0.2_gd1056_seed3/system/shearCellDict \
    && fail "partOf went into the point's shearCellDict"
list=$(shearCellSweep -case base -dict base/system/sweepDict3 -group more -list 2>&1) \
    || fail "-group more was refused: $list"
[ "$(echo $list)" = "tiny/phi0.2_gd528_seed2 tiny/phi0.2_gd528_seed3 tiny/phi0.2_gd1056_seed2 tiny/phi0.2_gd1056_seed3" ] \
    || fail "-group more should list its 4 packings only: $(echo $list)"
list=$(shearCellSweep -case base -dict base/system/sweepDict3 -group tiny -list 2>&1)
[ "$(echo $list)" = "$expected" ] || fail "-group tiny should list its points and its packings': $(echo $list)"
msg=$(shearCellSweep -case base -dict base/system/sweepDict3 -group tinny -list 2>&1) \
    && fail "-group tinny (no such group) was accepted"
echo "$msg" | grep -q -- "-group tinny: no such group in .*sweepDict3 (the groups: tiny more)" \
    || fail "the message for -group of no group: $msg"
sed -i 's/seed (2 3);/seed (1 2);/' base/system/sweepDict3
msg=$(shearCellSweep -case base -dict base/system/sweepDict3 -list 2>&1) \
    && fail "two groups making the same point were accepted"
echo "$msg" | grep -q 'groups more and tiny both make point tiny/phi0.2_gd528' \
    || fail "the message for a point made twice: $msg"
sed -i 's/partOf tiny;/partOf tinny;/' base/system/sweepDict3
msg=$(shearCellSweep -case base -dict base/system/sweepDict3 -list 2>&1) \
    && fail "a group part of no group was accepted"
echo "$msg" | grep -q "groups/more/partOf: no group 'tinny'" \
    || fail "the message for partOf of no group: $msg"
note "ok: packings 2 and 3 of phi 0.2 join group tiny, -group more lists them alone, -group tinny is refused; a point made twice and a partOf of no group are refused"

echo "PASS"
#------------------------------------------------------------------------------
