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
expect_out "design             $DEF (default-regulated)"
expect_out "valid              yes"
expect_out "holes              20"
expect_out "supply             regulated at 1500.0 Pa above ambient"
expect_out "recommended        1500.0 Pa above ambient (153.0 mmH2O)"
expect_out "calibrated         no: jet coefficient 0.536 derived"
expect_out "robust J           0."
expect_out "over 64 draws of the prior (10th-90th percentile 0."
expect_out "supply ample       in "
expect_out "nominal J          0."
expect_out "lyapunov "
expect_out "releases           128 x 30s at dt 1ms, seed 1"
end

begin json-keys
run evaluate --json "$DEF" "$ROOT/designs/small.xml"
expect_status 0
[ "$(wc -l < "$T/out")" -eq 2 ] || fail "$(wc -l < "$T/out") lines for two designs"
for k in design valid violations holes objective coverage entropy lyapunov zero_one chaotic_fraction \
	free_swing_fraction releases duration_s dt_s seed plenum_pressure_pa max_pressure_pa \
	recommended_pressure_pa recommended_mm_h2o valve_curve kappa calibrated robust_j robust_j_p10 \
	robust_j_p90 nominal_j ample_share draws; do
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
# 3 cfm through the 20 holes at the CFD study's Cd (0.7196 for #32, each
# drill's relative to it) holds 90.1 Pa (the orifice equation)
expect_out "supply             84.95 l/min (3.00 cfm) behind a valve: at most 90.1 Pa above ambient"
expect_out "valve curve        64 Pa: "
expect_out "recommended        "
end

begin valve-json
run evaluate --json --releases 8 "$ROOT/designs/default.xml"
expect_status 0
python3 - "$T/out" <<'PY' || fail "valve curve: $(cat "$T/out")"
import json, sys
r = json.loads(open(sys.argv[1]).readline())
curve = r["valve_curve"]
ps = [p for p, j in curve]
assert len(curve) >= 2 and ps == sorted(ps), curve
assert abs(ps[-1] - r["max_pressure_pa"]) < 1e-9 and abs(r["max_pressure_pa"] - 90.07) < 0.01
assert r["recommended_pressure_pa"] in ps
assert abs(r["recommended_mm_h2o"] * 9.80665 - r["recommended_pressure_pa"]) < 1e-9
# The nominal J is the mean over the recommended setting's band, a factor
# sqrt(2) each way; the objective is the robust J, within its percentiles
p0 = r["recommended_pressure_pa"]
band = [j for p, j in curve if p0 / 2**0.5 * (1 - 1e-9) <= p <= p0 * 2**0.5 * (1 + 1e-9)]
assert abs(sum(band) / len(band) - r["nominal_j"]) < 1e-12, (band, r["nominal_j"])
assert r["objective"] == r["robust_j"] and r["draws"] == 64, r
assert r["robust_j_p10"] <= r["robust_j_p90"] and 0 <= r["ample_share"] <= 1, r
PY
end

begin fixed-pressure
run evaluate --json --releases 8 --pressure 13mmH2O "$ROOT/designs/default.xml"
expect_status 0
grep -q '"valve_curve":\[\[127.4864' "$T/out" || fail "13 mmH2O is not 127.486 Pa: $(head -c 600 "$T/out")"
grep -q '"recommended_pressure_pa":127.4864' "$T/out" || fail "one setting only"
run evaluate --pressure -3Pa "$ROOT/designs/default.xml"
expect_status 2
expect_err "--pressure must be between 0 and 10MPa"
run evaluate --pressure 13 "$ROOT/designs/default.xml"
expect_status 2
expect_err "mmH2O"
end

begin tolerances
run evaluate --json --releases 8 --duration 10s --tolerances "$ROOT/designs/default-regulated.xml"
expect_status 0
python3 - "$T/out" <<'PY' || fail "tolerances: $(cat "$T/out")"
import json, sys
t = json.loads(open(sys.argv[1]).readline())["tolerances"]
assert t["samples"] == 16
assert t["min"] <= t["q25"] <= t["median"] <= t["q75"] <= t["max"]
assert t["sd"] > 0 and t["min"] < t["max"], t
PY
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
