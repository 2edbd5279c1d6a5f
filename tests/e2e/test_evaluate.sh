#!/bin/sh
# tests/e2e/test_evaluate.sh: `plenum evaluate` end to end: the table, JSON
# lines with every key the issue names, bit-identical output across runs,
# --threads 1, 2 and 4 and the reference path, an invalid design scored and
# reported with exit 1, the flow supply's plenum pressure, no holes scoring
# near 0, and usage errors.
. "$(dirname "$0")/lib.sh"

DEF=$ROOT/designs/default-regulated.xml
cd "$T" || exit 1

begin help
run evaluate --help
expect_status 0
for o in --releases --duration --dt --seed --stream --threads --json; do
	expect_out "$o"
done
end

begin table
run evaluate "$DEF"
expect_status 0
expect_out "design             $DEF (default)"
expect_out "valid              yes"
expect_out "holes              20"
expect_out "plenum pressure    102500.0 Pa"
expect_out "objective J        0."
expect_out "lyapunov "
expect_out "releases           128 x 30s at dt 1ms, seed 1"
end

begin json-keys
run evaluate --json "$DEF" "$ROOT/designs/small.xml"
expect_status 0
[ "$(wc -l < "$T/out")" -eq 2 ] || fail "$(wc -l < "$T/out") lines for two designs"
for k in design valid violations holes objective coverage entropy lyapunov zero_one chaotic_fraction \
	free_swing_fraction releases duration_s dt_s seed plenum_pressure_pa; do
	[ "$(grep -c "\"$k\":" "$T/out")" -eq 2 ] || fail "key $k missing"
done
head -n 1 "$T/out" | grep -q '"valid":true,"violations":\[\],"holes":20,' || fail "first line: $(head -c 200 "$T/out")"
# default.xml is chaotic: a positive exponent.
sed -n 1p "$T/out" | sed 's/.*"lyapunov":\([-0-9.e]*\).*/\1/' | awk '{ exit !($1 > 0) }' \
	|| fail "default.xml's lyapunov is not positive"
end

begin deterministic
run evaluate --json --releases 16 --duration 20s "$DEF"
cp "$T/out" "$T/base.json"
run evaluate --json --releases 16 --duration 20s "$DEF"
cmp -s "$T/out" "$T/base.json" || fail "two runs differ"
for n in 1 2 4; do
	run evaluate --json --releases 16 --duration 20s --threads $n "$DEF"
	cmp -s "$T/out" "$T/base.json" || fail "--threads $n differs"
done
run evaluate --json --releases 16 --duration 20s --reference "$DEF"
cmp -s "$T/out" "$T/base.json" || fail "--reference differs"
run evaluate --json --releases 16 --duration 20s --stream 1 "$DEF"
cmp -s "$T/out" "$T/base.json" && fail "another stream gave the same result"
end

begin invalid-design
sed 's|<hole id="2" x="5.310201972987833mm"|<hole id="2" x="-20.44667085423202mm" y="31.794760662755674mm" drill="#30"/><hole id="21" x="5.310201972987833mm"|' \
	"$DEF" > "$T/close.xml"
run evaluate --json --releases 8 "$T/close.xml"
expect_status 1
expect_out '"valid":false,"violations":["holes 1 and 2 are'
expect_out '"objective":0.'
expect_out '"holes":21'
run evaluate --releases 8 "$T/close.xml"
expect_status 1
expect_out "valid              no: 1 violation"
end

begin flow-pressure
run evaluate --releases 8 "$ROOT/designs/default.xml"
expect_status 0
expect_out "plenum pressure    101"
expect_out "from a flow of 84.95 l/min"
end

begin no-holes
sed '/<hole /d' "$DEF" > "$T/none.xml"
run evaluate --json "$T/none.xml"
expect_status 0
expect_out '"chaotic_fraction":0,'
sed 's/.*"objective":\([-0-9.e]*\).*/\1/' "$T/out" | awk '{ exit !($1 < 0.05) }' || fail "J without holes: $(cat "$T/out")"
end

begin bad-input
run evaluate
expect_status 2
run evaluate --releases 0 "$DEF"
expect_status 2
run evaluate --threads x "$DEF"
expect_status 2
run evaluate --duration 30 "$DEF"
expect_status 2
expect_err "--duration"
run evaluate --model magnetic "$DEF"
expect_status 2
run evaluate "$T/missing.xml"
expect_status 1
expect_err "plenum: "
run evaluate --json --releases 4 "$T/missing.xml" "$DEF"
expect_status 1
[ "$(wc -l < "$T/out")" -eq 1 ] || fail "the readable design was not scored after the missing one"
end
