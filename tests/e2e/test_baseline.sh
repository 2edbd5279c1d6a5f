# tests/e2e/test_baseline.sh: `plenum evaluate --baseline N`, the verdict on a
# layout against random layouts (issue 7).  Baseline layout k is the one
# `plenum random --base DESIGN -n COUNT --seed S+k` writes, so the expected
# percentile is computed here from layouts scored one by one.
. "$(dirname "$0")/lib.sh"

EV="--releases 16 --duration 10s --threads 2"
json_key() { sed -n "s/.*\"$1\":\([^,}]*\).*/\1/p" "$2"; }

begin baseline_json_keys
run evaluate "$ROOT/designs/default-regulated.xml" $EV --baseline 4 --json
expect_status 0
expect_out '"baseline_n":4'
grep -q '"baseline_percentile":' "$T/out" || fail "no baseline_percentile"
grep -q '"baseline_median":' "$T/out" || fail "no baseline_median"
end

begin baseline_table_verdict
run evaluate "$ROOT/designs/default-regulated.xml" $EV --baseline 4
expect_status 0
expect_out 'random layouts (their median J'
grep -Eq '^verdict +better than [0-9]+ % of 4 random layouts' "$T/out" || fail "no verdict line: $(cat "$T/out")"
end

# The best of ten random layouts (seeds 11..20, scored one by one here)
# judged against five others of them: it is above every one, so its
# percentile is known to be 100, and the median is known too.
begin baseline_percentile_known
best=0
bestj=-1
for s in 11 12 13 14 15 16 17 18 19 20; do
	"$PLENUM" random --base "$ROOT/designs/default-regulated.xml" -n 20 --seed $s -o "$T/r$s.xml" 2>/dev/null
	"$PLENUM" evaluate "$T/r$s.xml" $EV --json > "$T/r$s.json"
	j=$(json_key objective "$T/r$s.json")
	echo "$s $j" >> "$T/all.txt"
	if awk -v a="$j" -v b="$bestj" 'BEGIN { exit !(a > b) }'; then best=$s; bestj=$j; fi
done
if [ "$best" -ge 16 ]; then first=11; else first=16; fi
awk -v f="$first" '$1 >= f && $1 < f + 5 { print $2 }' "$T/all.txt" > "$T/base.txt"
run evaluate "$T/r$best.xml" $EV --baseline 5 --baseline-seed "$first" --json
expect_status 0
got=$(json_key baseline_percentile "$T/out")
want=$(awk -v j="$bestj" '{ n++; if ($1 < j) b += 1; else if ($1 == j) b += 0.5 } END { print 100 * b / n }' "$T/base.txt")
[ "$want" = 100 ] || fail "the best layout should be above the other five (computed $want)"
near "$got" 100 0 || fail "percentile $got, expected 100"
med=$(json_key baseline_median "$T/out")
wantmed=$(sort -g "$T/base.txt" | sed -n 3p)
near "$med" "$wantmed" 0 || fail "median $med, expected $wantmed"
end

# A design with no holes against random layouts with no holes: every J is
# the same, ties count half, so the percentile is 50 and the median is J.
begin baseline_ties_count_half
cat > "$T/empty.xml" <<'XML'
<?xml version="1.0" encoding="UTF-8"?>
<design xmlns="urn:plenum:design:1" name="empty"><holes/></design>
XML
run evaluate "$T/empty.xml" $EV --baseline 3 --json
expect_status 0
near "$(json_key baseline_percentile "$T/out")" 50 1e-12 || fail "percentile $(json_key baseline_percentile "$T/out"), expected 50"
near "$(json_key baseline_median "$T/out")" "$(json_key objective "$T/out")" 0 || fail "median differs from J"
end

begin baseline_usage_errors
run evaluate "$ROOT/designs/default-regulated.xml" --baseline 0
expect_status 2
run evaluate "$ROOT/designs/default-regulated.xml" --baseline many
expect_status 2
end

# A count that random layouts cannot reach (a square lattice just over the
# spacing is denser than random sequential placement can jam) is an input
# error, not a crash.
begin baseline_impossible_count
{
	echo '<?xml version="1.0" encoding="UTF-8"?>'
	echo '<design xmlns="urn:plenum:design:1" name="lattice"><holes>'
	awk 'BEGIN { id = 0; for (i = 0; i < 10; i++) for (j = 0; j < 10; j++)
		printf "<hole id=\"%d\" x=\"%.3fin\" y=\"%.3fin\" drill=\"#40\"/>\n", ++id, -1.845 + 0.41 * i, -1.845 + 0.41 * j }'
	echo '</holes></design>'
} > "$T/lattice.xml"
"$PLENUM" check "$T/lattice.xml" > /dev/null || fail "the lattice design should be valid"
run evaluate "$T/lattice.xml" $EV --baseline 2
expect_status 1
expect_err 'baseline layout 0'
expect_err 'fitted'
expect_no_crash
end
