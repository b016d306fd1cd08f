#!/bin/bash
#------------------------------------------------------------------------------
# Dilute random suspensions in the shear cell (D = 8 cells, gap 8 D):
# eta_r - 1 = [eta] phi + k phi^2 fitted over phi = 0.01..0.05 and two
# seeds gives [eta] within 15 % of Einstein's 2.5.
#------------------------------------------------------------------------------
. "$LBMDEMFOAM_PROJECT_DIR/tests/cases/caseFunctions"

cp -r "$tutorials/lbmDem/einsteinViscosity" ein
(cd ein && ./Allclean && ./Allrun -phi "0.01 0.03 0.05" -seeds "1 2") > log.einstein 2>&1 \
    || fail "the Einstein runs failed: $(tail -5 log.einstein)"
cat ein/einstein.dat ein/log.fit

read eta sigma < <(sed -n 's/^intrinsic viscosity \[eta\] \([^ ]*\) +- \([^ ]*\)$/\1 \2/p' ein/log.fit)
[ -n "$eta" ] || fail "no fit result"
checkRange "$eta" 2.125 2.875 "intrinsic viscosity [eta] (Einstein 2.5, +-15 %)"
checkLess "$sigma" 0.3 "uncertainty of [eta]"

echo "PASS"
#------------------------------------------------------------------------------
