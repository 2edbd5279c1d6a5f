#!/bin/sh
# tests/e2e/test_calibrate.sh: `plenum calibrate` end to end: the bench
# measurements recorded in a copy of the design, read back and reported by
# check and evaluate, the calibrated jet and damping used by simulate (a
# hole under the rest point settles at the measured deflection), pressures
# in mm and inches of water, and the deflections the model cannot make
# refused with the reason and nothing written.
. "$(dirname "$0")/lib.sh"

DEF=$ROOT/designs/default.xml
cd "$T" || exit 1

begin help
run calibrate --help
expect_status 0
for o in --drill --pressure --deflection --halving --output; do
	expect_out "$o"
done
end

begin records
run calibrate "$DEF" --drill '#32' --pressure 13mmH2O --deflection 6mm --halving 40 -o cal.xml
expect_status 0
expect_err "jet coefficient 0.912"
expect_err "quality factor 181.3"
grep -q '<calibration drill="#32" pressure="13mmH2O" deflection="6mm" halving="40"/>' cal.xml ||
	fail "no calibration element: $(grep calibration cal.xml)"
run check cal.xml
expect_status 0
expect_out "calibrated yes: #32 hole at 127.5 Pa (13.0 mmH2O) deflects the tip 6.00 mm: jet coefficient 0.912; amplitude halves in 40 swings: Q 181.3"
run evaluate --json --releases 8 cal.xml
expect_status 0
grep -q '"calibrated":true' "$T/out" || fail "evaluate: not calibrated"
grep -q '"jet_coefficient":0.912' "$T/out" || fail "evaluate: $(head -c 300 "$T/out")"
run check "$DEF"
expect_out "calibrated no: jet coefficient 0.509 derived"
end

# One #32 hole under the rest point, at the manometer's pressure: released
# 0.1 mm from rest with the calibrated damping, the tip settles 6 mm away.
begin settles-at-deflection
cat > one.xml <<'XML'
<?xml version="1.0" encoding="UTF-8"?>
<design xmlns="urn:plenum:design:1" name="one">
  <holes><hole id="1" x="0mm" y="0mm" drill="#32"/></holes>
</design>
XML
run calibrate one.xml --drill '#32' --pressure 0.5118inH2O --deflection 6mm --halving 8 -o one-cal.xml
expect_status 0
run simulate one-cal.xml --pressure 0.5118inH2O --start 0.1mm,0mm --duration 300s --sample 1s -o run.tsv
expect_status 0
r=$(tail -n 1 run.tsv | cut -f 4)
near "$r" 0.006 0.0003 || fail "settled at r = $r m, measured 0.006 m"
end

begin refused
run calibrate "$DEF" --drill '#32' --pressure 13mmH2O --deflection 25mm -o bad.xml
expect_status 1
expect_err "cannot come from the jet"
expect_err "cone radius (19.0 mm)"
expect_no_file bad.xml
run calibrate "$DEF" --drill '#32' --pressure 13Pa --deflection 18mm -o bad.xml
expect_status 1
expect_err "more than the 2 of the jet's whole momentum flux"
expect_no_file bad.xml
run calibrate "$DEF" --drill '#32' --pressure 13 --deflection 6mm -o bad.xml
expect_status 2
expect_err "mmH2O"
run calibrate "$DEF" --drill '#99' --pressure 13mmH2O --deflection 6mm -o bad.xml
expect_status 2
run calibrate "$DEF" --pressure 13mmH2O --deflection 6mm -o bad.xml
expect_status 2
expect_err "--drill, --pressure and --deflection are all needed"
run calibrate "$DEF" --drill '#32' --pressure 13mmH2O --deflection 6mm -o bad.tsv
expect_status 2
expect_no_file bad.tsv
expect_no_file bad.xml
end

