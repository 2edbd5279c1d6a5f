#!/bin/sh
# tests/e2e/test_simulate.sh: `plenum simulate` end to end: every output
# format (tsv and csv columns, the paper's output.txt layout that its
# Appendix IV gnuplot script reads, png/svg/pdf plots), the seeded random
# start, the butterfly comparison on stderr, the paper model's step, and
# bad input: usage errors exit 2, bad designs exit 1, no output is left.
. "$(dirname "$0")/lib.sh"

DEF=$ROOT/designs/default-regulated.xml
cd "$T" || exit 1

begin help
run simulate --help
expect_status 0
for o in --start --velocity --duration --dt --sample --model --damping --seed --compare --format; do
	expect_out "$o"
done
end

begin tsv-columns
run simulate "$DEF" --start 20mm,-30mm --duration 2s --sample 10ms -o "$T/a.tsv"
expect_status 0
[ "$(head -n 1 "$T/a.tsv")" = "$(printf 't\tx\ty\tr\tvx\tvy\tenergy\tp_jets\tp_damping')" ] ||
	fail "header: $(head -n 1 "$T/a.tsv")"
# 2 s in 10 ms samples, the start included: 201 rows and the header.
[ "$(wc -l < "$T/a.tsv")" -eq 202 ] || fail "$(wc -l < "$T/a.tsv") lines, expected 202"
# The first row is the start at rest; r is |(x, y)|; energy is conserved to 1e-4.
awk -F '\t' 'NR == 2 { if ($1 != 0 || $2 != 0.02 || $3 != -0.03 || $5 != 0 || $6 != 0) exit 1; e0 = $7 }
	NR > 1 { r = sqrt($2 * $2 + $3 * $3); d = r - $4; if (d < 0) d = -d; if (d > 1e-9) exit 1
		de = ($7 - e0) / e0; if (de < 0) de = -de; if (de > 1e-4) exit 1 }
	END { if ($1 != 2) exit 1 }' "$T/a.tsv" || fail "rows of a.tsv are wrong: $(sed -n 2,3p "$T/a.tsv")"
end

begin power-columns
# Undamped, the damping takes nothing; the jets push where the tip meets them.
awk -F '\t' 'NR > 1 { if ($9 != "0") exit 1; if ($8 != "0") j = 1 } END { exit !j }' "$T/a.tsv" ||
	fail "undamped: p_damping not 0, or p_jets 0 throughout"
# The air off: the jets put in exactly 0, and the damping takes m w/Q v^2
# (m_eff 5 g, w^2 = k / m_eff with k = 6 g g / L), to the 1e-8 that the
# printed 10 digits allow; over the run that is what the energy lost, to
# the trapezoid rule's 1e-3.
run simulate "$DEF" --start 20mm,-30mm --duration 20s --sample 1ms --pressure 0Pa --damping 30 -o "$T/off.tsv"
expect_status 0
awk -F '\t' 'NR == 2 { e0 = $7 } NR > 1 {
		if ($8 != "0") { print "p_jets " $8 " at t = " $1; exit 1 }
		w = sqrt(0.006 * 9.8 / 0.445 / 0.005); v2 = $5 * $5 + $6 * $6; want = 0.005 * w / 30 * v2
		d = $9 - want; if (d < 0) d = -d; if (d > 1e-8 * want + 1e-18) { print "p_damping " $9 ", want " want; exit 1 }
		if (NR > 2) lost += 0.5 * ($1 - t) * ($9 + p); t = $1; p = $9; e = $7 }
	END { d = (e0 - e) - lost; if (d < 0) d = -d; if (!(lost > 0) || d > 1e-3 * lost) { print "lost " e0 - e ", damping " lost; exit 1 } }' \
	"$T/off.tsv" || fail "the air off: the power columns are wrong"
end

begin csv-and-stdout
run simulate "$DEF" --start 20mm,-30mm --duration 2s --sample 10ms -o "$T/a.csv"
expect_status 0
[ "$(head -n 1 "$T/a.csv")" = "t,x,y,r,vx,vy,energy,p_jets,p_damping" ] ||
	fail "csv header: $(head -n 1 "$T/a.csv")"
tr ',' '\t' < "$T/a.csv" | cmp -s - "$T/a.tsv" || fail "csv and tsv differ in more than the separator"
run simulate "$DEF" --start 20mm,-30mm --duration 2s --sample 10ms -o -
expect_status 0
cmp -s "$T/out" "$T/a.tsv" || fail "-o - did not write the tsv to standard output"
end

begin random-start
run simulate "$DEF" --duration 1s --seed 7 -o "$T/r1.tsv"
expect_status 0
expect_err "plenum: start ("
expect_err "seed 7"
run simulate "$DEF" --duration 1s --seed 7 -o "$T/r2.tsv"
cmp -s "$T/r1.tsv" "$T/r2.tsv" || fail "the same seed gave different runs"
run simulate "$DEF" --duration 1s --seed 8 -o "$T/r3.tsv"
cmp -s "$T/r1.tsv" "$T/r3.tsv" && fail "another seed gave the same run"
# The start lies in the 4 in patch, at rest.
awk -F '\t' 'NR == 2 { if ($2 < -0.0508 || $2 > 0.0508 || $3 < -0.0508 || $3 > 0.0508 || $5 != 0) exit 1 }' \
	"$T/r1.tsv" || fail "random start outside the array region: $(sed -n 2p "$T/r1.tsv")"
end

begin paper-txt
run simulate "$ROOT/designs/paper-simulation.xml" --model paper --start -0.08m,0.09m --duration 1000s \
	-o "$T/output.txt"
expect_status 0
f=$T/output.txt
[ "$(sed -n 1p "$f")" = "$(printf 'Parameter\tValue\tUnits')" ] || fail "line 1: $(sed -n 1p "$f")"
[ "$(sed -n 2p "$f")" = "$(printf 'number of apertures = \t20')" ] || fail "line 2: $(sed -n 2p "$f")"
[ "$(sed -n 3p "$f")" = "$(printf 'pendulum length = \t0.4450000\tmeters')" ] || fail "line 3: $(sed -n 3p "$f")"
[ "$(sed -n 12p "$f")" = "$(printf 'delta-t = \t0.0500000\tseconds')" ] || fail "line 12: $(sed -n 12p "$f")"
[ "$(sed -n 13p "$f")" = "$(printf 'pendulum initial x = \t-0.0800000\tmeters')" ] || fail "line 13: $(sed -n 13p "$f")"
# Two blank lines, the holes' header line (17 lines so far: graph.gnu's
# `skip 17`), 20 holes, two blank lines, then x y r for each of the paper's
# 20000 ticks: the blocks gnuplot's `index 0` and `index 1` read.
[ -z "$(sed -n 15p "$f")" ] && [ -z "$(sed -n 16p "$f")" ] || fail "lines 15-16 are not blank"
[ "$(sed -n 17p "$f")" = "$(printf '#x\ty\thole (m)')" ] || fail "line 17: $(sed -n 17p "$f")"
[ -z "$(sed -n 38p "$f")" ] && [ -z "$(sed -n 39p "$f")" ] || fail "lines 38-39 are not blank"
[ "$(wc -l < "$f")" -eq 20039 ] || fail "$(wc -l < "$f") lines, expected 20039"
awk -F '\t' 'NR >= 18 && NR <= 37 { if (NF != 3 || $3 < 0.0024 || $3 > 0.0039) exit 1 }
	NR >= 40 { if (NF != 3 || $1 !~ /^-?[0-9]+\.[0-9][0-9][0-9][0-9][0-9]$/) exit 1 }' "$f" \
	|| fail "hole or trajectory rows malformed"
# The paper's graph.gnu (Appendix IV) reads every hole and every tick.
if command -v gnuplot > /dev/null 2>&1; then
	n=$(cd "$T" && gnuplot -e "stats 'output.txt' skip 17 index 0 u 1:2 nooutput; print STATS_records; stats 'output.txt' skip 17 index 1 u 1:2 nooutput; print STATS_records" 2>&1 | tr '\n' ' ')
	[ "$n" = "20 20000 " ] || fail "graph.gnu's blocks hold '$n' records, expected 20 holes and 20000 ticks"
fi
end

begin paper-model-step
run simulate "$DEF" --model paper --start 10mm,0mm --duration 1s -o "$T/p.tsv"
expect_status 0
[ "$(sed -n 3p "$T/p.tsv" | cut -f 1)" = "0.05" ] || fail "paper model's step is not 50 ms: $(sed -n 3p "$T/p.tsv")"
end

begin plots
for ext in png svg pdf; do
	run simulate "$DEF" --start 20mm,-30mm --duration 5s -o "$T/plot.$ext"
	expect_status 0
	expect_file "$T/plot.$ext"
done
head -c 8 "$T/plot.png" | od -An -c | grep -q 'P   N   G' || fail "plot.png is not a PNG"
grep -q '<svg' "$T/plot.svg" || fail "plot.svg is not an SVG"
[ "$(head -c 5 "$T/plot.pdf")" = "%PDF-" ] || fail "plot.pdf is not a PDF"
if command -v pdfinfo > /dev/null 2>&1; then
	pdfinfo "$T/plot.pdf" | grep -q '^Pages: *1$' || fail "plot.pdf has not one page"
fi
if command -v pdftotext > /dev/null 2>&1; then
	pdftotext "$T/plot.pdf" - | grep -q 'x (mm)' || fail "the plot's axis is not labelled in mm"
fi
end

begin compare
run simulate "$DEF" --start 20mm,-30mm --compare 1e-7m,0m --duration 60s -o "$T/c.tsv"
expect_status 0
expect_err "first differ by more than 1 cm at t = "
expect_err "run 1 from (0.0200000, -0.0300000) m: entries into a cone"
expect_err "run 2 from (0.0200001, -0.0300000) m: entries into a cone"
expect_err "cone-x (m)"
t=$(sed -n 's/.*more than 1 cm at t = \([0-9.]*\) s.*/\1/p' "$T/err")
[ -n "$t" ] && awk -v t="$t" 'BEGIN { exit !(t > 0 && t <= 60) }' || fail "divergence time '$t' not within 60 s"
head -n 1 "$T/c.tsv" | grep -q "energy	p_jets	p_damping	x2	y2	r2	vx2	vy2	energy2	p_jets2	p_damping2$" ||
	fail "compare tsv lacks the second run's columns"
run simulate "$DEF" --start 20mm,-30mm --compare 1e-7m,0m --duration 20s -o "$T/c.png"
expect_status 0
expect_file "$T/c.png"
end

begin bad-input
run simulate "$DEF" --bogus -o "$T/x.tsv"
expect_status 2
run simulate "$DEF" --start 20,30 -o "$T/x.tsv"
expect_status 2
expect_err "--start"
run simulate "$DEF" --dt 0s -o "$T/x.tsv"
expect_status 2
run simulate "$DEF" --damping -1 -o "$T/x.tsv"
expect_status 2
run simulate "$DEF" --model magnetic -o "$T/x.tsv"
expect_status 2
run simulate "$DEF"
expect_status 2
expect_err "-o"
run simulate "$DEF" -o "$T/x.doc"
expect_status 2
run simulate "$DEF" --compare 1mm,0mm -o "$T/x.txt"
expect_status 2
run simulate "$T/missing.xml" -o "$T/x.tsv"
expect_status 1
expect_err "plenum: "
expect_no_file "$T/x.tsv"
printf '<design xmlns="urn:plenum:design:1"><holes>' > "$T/broken.xml"
run simulate "$T/broken.xml" -o "$T/x.tsv"
expect_status 1
expect_no_crash
expect_no_file "$T/x.tsv"
printf 'precious\n' > "$T/keep.tsv"
run simulate "$T/broken.xml" -o "$T/keep.tsv"
expect_status 1
[ "$(cat "$T/keep.tsv")" = precious ] || fail "a failing run changed its output file"
end
