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
run calibrate "$DEF" --drill '#32' --pressure 13mmH2O --deflection 4.5mm --halving 40 -o cal.xml
expect_status 0
expect_err "jet coefficient 0.683"
expect_err "quality factor 181.3"
grep -q '<calibration drill="#32" pressure="13mmH2O" deflection="4.5mm" halving="40"/>' cal.xml ||
	fail "no calibration element: $(grep calibration cal.xml)"
run check cal.xml
expect_status 0
expect_out "calibrated yes: #32 hole at 127.5 Pa (13.0 mmH2O) deflects the tip 4.50 mm: jet coefficient 0.683; amplitude halves in 40 swings: Q 181.3"
run evaluate --json --releases 8 cal.xml
expect_status 0
grep -q '"calibrated":true' "$T/out" || fail "evaluate: not calibrated"
grep -q '"jet_coefficient":0.682' "$T/out" || fail "evaluate: $(head -c 300 "$T/out")"
run check "$DEF"
expect_out "calibrated no: jet coefficient 0.536 derived"
end

# A jet coefficient beyond the prior's span about the CFD study's C,
# 0.30-0.77, is taken, with a warning: 9.9 mm at 13 mmH2O gives C 1.503.
begin warns
run calibrate "$DEF" --drill '#32' --pressure 13mmH2O --deflection 9.9mm -o warm.xml
expect_status 0
expect_err "jet coefficient 1.503"
expect_err "warning: a jet coefficient of 1.503 lies outside the 0.30-0.77 that the CFD study allows"
grep -q 'deflection="9.9mm"' warm.xml || fail "not recorded: $(grep calibration warm.xml)"
end

# The open-valve pressure: read at the finished sheet with the valve wide
# open, it becomes the valve's limit (max_pressure_pa) of this layout, and
# is carried to another layout by the orifice equation.
begin open-pressure
run calibrate "$DEF" --open-pressure 30mmH2O -o open.xml
expect_status 0
expect_err "open valve 30mmH2O through 161.7 mm2 of holes: the supply gives 7.51 cfm over the discharge coefficient"
grep -q 'open-pressure="30mmH2O" open-area="161.7' open.xml || fail "not recorded: $(grep calibration open.xml)"
run evaluate --json --releases 8 open.xml
expect_status 0
p=$(sed -n 's/.*"max_pressure_pa":\([0-9.e+-]*\).*/\1/p' "$T/out")
near "$p" 294.1995 2.9 || fail "max_pressure_pa $p, measured 294.2 Pa"
run check open.xml
expect_out "open valve 294.2 Pa (30.0 mmH2O) read through 161.7 mm2 of holes"
# Fewer holes hold more: the reading carried by (A_read / A)^2.
grep -v '<hole id="1[0-9]"' open.xml > fewer.xml
run check fewer.xml
expect_status 0
expect_out "carried to these holes'"
a=$(sed -n "s/.*carried to these holes' \([0-9.]*\) mm2: \([0-9.]*\) Pa.*/\1 \2/p" "$T/out")
set -- $a
near "$2" "$(awk -v a="$1" 'BEGIN { printf "%.6f", 294.1995 * (161.7433 / a) ^ 2 }')" 3 ||
	fail "carried: $a"
run calibrate "$DEF" --open-pressure 26mmH2O-32mmH2O -o range.xml
expect_status 0
grep -q 'open-pressure="26mmH2O" open-pressure-high="32mmH2O"' range.xml || fail "range: $(grep calibration range.xml)"
# A reading the prior cannot give is taken, and said so.
run calibrate "$DEF" --open-pressure 60mmH2O -o high.xml
expect_status 0
expect_err "warning: the reading contradicts the design's prior, which allows 3.31-7.06 cfm"
run calibrate "$DEF" --open-pressure 30mmH2O-20mmH2O -o bad.xml
expect_status 2
expect_no_file bad.xml
end

# A plenum pressure with no supply named is a regulated supply; at or below
# ambient it is refused.
begin plenum-pressure-alone
sed -E 's#<air [^>]*/>#<air plenum-pressure="90000Pa"/>#' "$DEF" > low.xml
run check low.xml
expect_status 1
expect_out "plenum pressure (90000 Pa) must be above ambient pressure (101000 Pa)"
sed -E 's#<air [^>]*/>#<air plenum-pressure="102500Pa"/>#' "$DEF" > reg.xml
run evaluate --json --releases 8 reg.xml
expect_status 0
grep -q '"supply":"pressure"' "$T/out" || fail "not regulated: $(head -c 300 "$T/out")"
grep -q '"max_pressure_pa":1500' "$T/out" || fail "not at 1500 Pa: $(head -c 600 "$T/out")"
end

# One #32 hole under the rest point, at the manometer's pressure: released
# 0.1 mm from rest with the calibrated damping, the tip settles 4.5 mm away.
begin settles-at-deflection
cat > one.xml <<'XML'
<?xml version="1.0" encoding="UTF-8"?>
<design xmlns="urn:plenum:design:1" name="one">
  <holes><hole id="1" x="0mm" y="0mm" drill="#32"/></holes>
</design>
XML
run calibrate one.xml --drill '#32' --pressure 0.5118inH2O --deflection 4.5mm --halving 8 -o one-cal.xml
expect_status 0
run simulate one-cal.xml --pressure 0.5118inH2O --start 0.1mm,0mm --duration 300s --sample 1s -o run.tsv
expect_status 0
r=$(tail -n 1 run.tsv | cut -f 4)
near "$r" 0.0045 0.0003 || fail "settled at r = $r m, measured 0.0045 m"
end

begin refused
# The #32 jet reaches the cone within 24.7 mm of the hole (1.3 r_cone, the
# computed push's last offset).
run calibrate "$DEF" --drill '#32' --pressure 13mmH2O --deflection 26mm -o bad.xml
expect_status 1
expect_err "cannot come from the jet"
expect_err "within 24.7 mm of it"
expect_no_file bad.xml
run calibrate "$DEF" --drill '#32' --pressure 13Pa --deflection 18mm -o bad.xml
expect_status 1
expect_err "outside the 0.05-5 any jet could give"
expect_no_file bad.xml
# A unit slip is refused with the unit that was probably meant.
run calibrate "$DEF" --drill '#32' --pressure 13kPa --deflection 4.5mm -o bad.xml
expect_status 1
expect_err "13kPa would push the tip 0.36 m with the derived jet coefficient 0.536"
expect_err "did you mean 13mmH2O?"
expect_no_file bad.xml
run calibrate "$DEF" --drill '#32' --pressure 13mmH2O --deflection 6in -o bad.xml
expect_status 1
expect_err "did you mean 6mm?"
expect_no_file bad.xml
run calibrate "$DEF" --drill '#32' --pressure 13 --deflection 4.5mm -o bad.xml
expect_status 2
expect_err "mmH2O"
run calibrate "$DEF" --drill '#99' --pressure 13mmH2O --deflection 4.5mm -o bad.xml
expect_status 2
run calibrate "$DEF" --pressure 13mmH2O --deflection 4.5mm -o bad.xml
expect_status 2
expect_err "--drill, --pressure and --deflection are all needed"
run calibrate "$DEF" --drill '#32' --pressure 13mmH2O --deflection 4.5mm -o bad.tsv
expect_status 2
expect_no_file bad.tsv
expect_no_file bad.xml
end

