#!/bin/sh
# tests/e2e/test_cfd.sh: the committed CFD tables (data/jet-force.tsv and
# data/cfd-*.tsv, docs/cfd.md; data/cfd-motion.tsv with tools/cfd/motion/
# too) are the ones the committed case files
# describe: each carries the hash that tools/cfd/hash.sh prints for
# tools/cfd/case/, so a change to a case file without a recomputed table
# fails here.  The force table is well formed.  Runs no solver (seconds).
. "$(dirname "$0")/lib.sh"

[ "${BUILD:-$ROOT/build}" = "$ROOT/build" ] || exit 0

hash=$(sh "$ROOT/tools/cfd/hash.sh")
table=$ROOT/data/jet-force.tsv

begin cfd/hash-matches-case-files
echo "$hash" | grep -qE '^[0-9a-f]{64}$' || fail "tools/cfd/hash.sh printed '$hash'"
for f in jet-force.tsv cfd-verify.tsv cfd-checks.tsv cfd-mesh.tsv cfd-runs.tsv; do
	[ -s "$ROOT/data/$f" ] || { fail "data/$f is missing"; continue; }
	h=$(sed -n 's/^# case_hash: //p' "$ROOT/data/$f" | head -n 1)
	[ "$h" = "$hash" ] || fail "data/$f was computed by case files $h, the committed ones hash to $hash (rerun make cfd)"
done
# The leaning cone's and the transient case's table carries the hash of
# tools/cfd/case/ and tools/cfd/motion/ together.
mhash=$(sh "$ROOT/tools/cfd/hash.sh" motion)
[ "$mhash" != "$hash" ] || fail "hash.sh motion printed the steady sweep's hash"
h=$(sed -n 's/^# case_hash: //p' "$ROOT/data/cfd-motion.tsv" | head -n 1)
[ "$h" = "$mhash" ] || fail "data/cfd-motion.tsv was computed by case files $h, the committed ones hash to $mhash (rerun python3 tools/cfd/sweep.py --motion run)"
[ "$(grep -vc '^#' "$ROOT/data/cfd-motion.tsv")" -gt 50 ] || fail "data/cfd-motion.tsv has too few rows"
# The top-hat exit's table carries the hash of tools/cfd/case/ and
# tools/cfd/nozzle/, and the checks were made from it.
nhash=$(sh "$ROOT/tools/cfd/hash.sh" nozzle)
[ "$nhash" != "$hash" ] && [ "$nhash" != "$mhash" ] || fail "hash.sh nozzle printed another family's hash"
h=$(sed -n 's/^# case_hash: //p' "$ROOT/data/cfd-nozzle.tsv" | head -n 1)
[ "$h" = "$nhash" ] || fail "data/cfd-nozzle.tsv was computed by case files $h, the committed ones hash to $nhash (rerun python3 tools/cfd/sweep.py --nozzle run)"
h=$(sed -n 's/^# nozzle_hash: //p' "$ROOT/data/cfd-checks.tsv" | head -n 1)
[ "$h" = "$nhash" ] || fail "data/cfd-checks.tsv was made from a top-hat table of case files $h, not $nhash (rerun python3 tools/cfd/verify.py)"
[ "$(grep -c 'top-hat exit: centreline' "$ROOT/data/cfd-checks.tsv")" -ge 10 ] || fail "data/cfd-checks.tsv checks fewer than two top-hat jets at x/D 2-10"
sh "$ROOT/tools/cfd/hash.sh" nosuch > /dev/null 2>&1 && fail "hash.sh accepted a family that does not exist"
end

begin cfd/hash-sees-a-change
# The hash of a copy of the case files with one byte added differs.
mkdir -p "$T/tools"
cp -R "$ROOT/tools/cfd" "$T/tools/cfd"
rm -rf "$T/tools/cfd/case/__pycache__"
h0=$(sh "$T/tools/cfd/hash.sh")
[ "$h0" = "$hash" ] || fail "a copy of tools/cfd hashes to $h0, not $hash"
m0=$(sh "$T/tools/cfd/hash.sh" motion)
printf '#\n' >> "$T/tools/cfd/motion/lean.py"
m1=$(sh "$T/tools/cfd/hash.sh" motion)
[ "$m1" != "$m0" ] || fail "editing motion/lean.py left the motion hash at $m1"
[ "$(sh "$T/tools/cfd/hash.sh")" = "$h0" ] || fail "editing motion/lean.py changed the steady sweep's hash"
n0=$(sh "$T/tools/cfd/hash.sh" nozzle)
printf '#\n' >> "$T/tools/cfd/nozzle/run.py"
[ "$(sh "$T/tools/cfd/hash.sh" nozzle)" != "$n0" ] || fail "editing nozzle/run.py left the nozzle hash"
[ "$(sh "$T/tools/cfd/hash.sh")" = "$h0" ] || fail "editing nozzle/run.py changed the steady sweep's hash"
printf '#\n' >> "$T/tools/cfd/case/foam.py"
h1=$(sh "$T/tools/cfd/hash.sh")
[ "$h1" != "$h0" ] || fail "editing case/foam.py left the hash at $h1"
[ "$(sh "$T/tools/cfd/hash.sh" motion)" != "$m1" ] || fail "editing case/foam.py left the motion hash"
[ "$(sh "$T/tools/cfd/hash.sh" nozzle)" != "$n0" ] || fail "editing case/foam.py left the nozzle hash"
end

begin cfd/force-table-well-formed
awk -F '\t' -v rc=0.019 '
	BEGIN { state = "head"; bad = ""; rows = 0 }
	function num(x) { return x ~ /^-?[0-9]+(\.[0-9]*)?([eE][-+]?[0-9]+)?$/ }
	state == "head" && /^# [A-Za-z_]+: ./ { keys[$0 ~ /^# case_hash: / ? "hash" : "x"] = 1; next }
	state == "head" {
		if ($0 != "drill\tpressure_pa\tgap_m\trho_m\trho_over_rc\tFx/(A dP)\tFz/(A dP)\tmdot_kg_s\tCd\tcells\tresidual\tused_for")
			bad = bad " header line " NR " is neither # key: value nor the columns;"
		state = "rows"; next
	}
	{
		rows++
		if (NF != 12) { bad = bad " row " NR " has " NF " fields;"; next }
		if ($1 != 40 && $1 != 32 && $1 != 25) bad = bad " row " NR " drill " $1 ";"
		for (i = 2; i <= 11; i++) if (!num($i)) bad = bad " row " NR " field " i " is " $i ";"
		if (!($2 > 0) || !($3 > 0) || $4 < 0) bad = bad " row " NR " pressure or gap or rho out of range;"
		d = $4 - $5 * rc; if (d < 0) d = -d
		if (d > 1e-6) bad = bad " row " NR " rho_m " $4 " is not rho_over_rc " $5 " times 19 mm;"
		if (!($9 > 0.3 && $9 < 1.0)) bad = bad " row " NR " Cd " $9 ";"
		if ($10 !~ /^[0-9]+$/ || $10 < 1000) bad = bad " row " NR " cells " $10 ";"
		if ($12 != "fit" && $12 != "check") bad = bad " row " NR " used_for " $12 ";"
		if ($5 == 0 && ($6 > 0.05 || $6 < -0.05)) bad = bad " row " NR " a centred cone feels a lateral force " $6 ";"
	}
	END {
		if (!keys["hash"]) bad = bad " no # case_hash line;"
		if (rows == 0) bad = bad " no rows;"
		if (bad != "") { print bad; exit 1 }
	}' "$table" > "$T/awk" 2>&1 || fail "$(cat "$T/awk")"
end

begin cfd/checks-are-the-results
# data/cfd-checks.tsv is what tools/cfd/verify.py makes of the committed
# results (data/cfd-verify.tsv and data/cfd-nozzle.tsv) now: a copy of
# tools/cfd and data/ remade gives the committed file byte for byte.
mkdir -p "$T/re/tools"
cp -R "$ROOT/tools/cfd" "$T/re/tools/cfd"
cp -R "$ROOT/data" "$T/re/data"
/usr/bin/python3 "$T/re/tools/cfd/verify.py" > /dev/null || fail "verify.py failed on a copy"
cmp -s "$T/re/data/cfd-checks.tsv" "$ROOT/data/cfd-checks.tsv" ||
	fail "data/cfd-checks.tsv is not what verify.py makes of the committed results (rerun python3 tools/cfd/verify.py)"
# and it would see a changed result
sed 's/^\(n-32-re4050\tfree\t32\t260.38\tUc_over_U0_x8\t\)[0-9.]*/\10.7/' "$ROOT/data/cfd-nozzle.tsv" > "$T/re/data/cfd-nozzle.tsv"
/usr/bin/python3 "$T/re/tools/cfd/verify.py" > /dev/null || fail "verify.py failed on an edited copy"
grep -q 'top-hat exit: centreline U_c/U_0 at x/D 8.*n-32-re4050	0.7	0.69	+0.01449	0.15	yes' "$T/re/data/cfd-checks.tsv" ||
	fail "verify.py did not check the edited top-hat result: $(grep 'x/D 8.*n-32-re4050' "$T/re/data/cfd-checks.tsv")"
end

begin cfd/docs-table-is-the-checks
# docs/cfd.md's table of the verification checks is data/cfd-checks.tsv's,
# row for row (tools/cfd/verify.py --markdown prints it).
/usr/bin/python3 "$ROOT/tools/cfd/verify.py" --markdown > "$T/want.md" || fail "verify.py --markdown failed"
awk '/^\| check \| case \| computed \| reference \| verdict \|$/ { on = 1 } on && !/^\|/ { exit } on' \
	"$ROOT/docs/cfd.md" > "$T/have.md"
[ "$(wc -l < "$T/want.md")" -gt 40 ] || fail "verify.py --markdown printed $(wc -l < "$T/want.md") lines"
diff "$T/want.md" "$T/have.md" > "$T/diff" || fail "docs/cfd.md's checks table is not data/cfd-checks.tsv's (python3 tools/cfd/verify.py --markdown): $(head -c 600 "$T/diff")"
end
