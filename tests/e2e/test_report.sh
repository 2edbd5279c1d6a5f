#!/bin/sh
# tests/e2e/test_report.sh: `plenum report` (issue 8): page count and size
# (pdfinfo), every figure's title in the text (pdftotext), the exported data
# against `plenum evaluate --json` and against statistics recomputed here
# with awk from the exported samples, determinism, the creation date, a
# tracked run alone and compared with a design, and the refusals.  Short
# runs throughout; the default settings are timed in `make bench`.
. "$(dirname "$0")/lib.sh"

D=$ROOT/designs/default-regulated.xml
SHORT="--duration 60s --long 1000s --releases 8"

# pages PDF / size PDF: from pdfinfo.
pages() { pdfinfo "$1" 2>/dev/null | sed -n 's/^Pages: *//p'; }
size() { pdfinfo "$1" 2>/dev/null | sed -n 's/^Page size: *//p'; }
# key FILE KEY: the value of KEY in a summary.tsv.
key() { awk -F '\t' -v k="$2" '$1 == k { print $2 }' "$1"; }
# json LINE KEY: a number or string of a one-line JSON object.
json() { printf '%s\n' "$1" | sed -n "s/.*\"$2\":\"*\([^,\"}]*\).*/\1/p"; }
# has_text PDF TEXT: pdftotext finds TEXT on some page.
has_text() { pdftotext -layout "$1" - 2>/dev/null | grep -qF -- "$2" || fail "no '$2' in $1"; }
# legend_inside PDF PAGE: each histogram legend line of PAGE ("NAME (n = K)"
# and its fit) starts its text at least 28 pt (swatch and padding) right of
# the y tick label to its left, so the legend box keeps inside its frame.
legend_inside() {
	pdftotext -f "$2" -l "$2" -bbox "$1" - | awk '
	function attr(a) { match($0, a "=\"[^\"]*\""); return substr($0, RSTART + length(a) + 2, RLENGTH - length(a) - 3) + 0 }
	/<word / {
		n++; x0[n] = attr("xMin"); y0[n] = attr("yMin"); x1[n] = attr("xMax")
		w = $0; sub(/.*">/, "", w); sub(/<.*/, "", w); wt[n] = w
	}
	END {
		for (i = 2; i < n; i++) {
			if (wt[i + 1] != "(n" && wt[i] != "normal" && !(wt[i] == "fit:" && wt[i - 1] != "normal"))
				continue
			left = -1
			for (j = 1; j <= n; j++)
				if (wt[j] ~ /^-?[0-9.]+$/ && x1[j] < x0[i] && x0[i] - x1[j] < 150 &&
				    y0[j] > y0[i] - 25 && y0[j] < y0[i] + 40 && x1[j] > left)
					left = x1[j]
			checked++
			if (left >= 0 && x0[i] - left < 28) {
				printf "legend \"%s\" at %.1f pt, the tick label ends at %.1f pt\n", wt[i], x0[i], left
				bad = 1
			}
		}
		if (!checked) { print "no legend"; bad = 1 }
		exit bad
	}'
}

begin "report/design: 9 letter pages with every figure's title"
run report "$D" -o "$T/r.pdf" $SHORT --data "$T/data"
expect_status 0
expect_file "$T/r.pdf"
[ "$(pages "$T/r.pdf")" = 9 ] || fail "pages: $(pages "$T/r.pdf"), expected 9"
size "$T/r.pdf" | grep -q '^612 x 792 pts (letter)' || fail "page size: $(size "$T/r.pdf")"
for title in "Summary: chaotic coverage and parameters" \
	"Layout: holes at true size, numbered, with drills" \
	"Trajectories from four release points" \
	"Fig. 7: radial distance of the tip, sampled each second" \
	"Fig. 8: differences in radial position at 0.05 s" \
	"Fig. 9: x-positions" "Fig. 9: y-positions" \
	"Butterfly experiment: two starts 1e-7 m apart" \
	"Fig. 10: radial distance of two starts against time" \
	"Table I: hole interactions before the divergence" \
	"Fig. 11: DFT of r over portions of the run, DC removed" \
	"Parameters (as the paper's Appendix V)" "Pendulum length" "Cone apex half angle" \
	"The valve: J against the plenum pressure" "plenum pressure above ambient (Pa)" \
	"Energy budget: what the jets put in and the damping takes out" \
	"Work done on the pendulum since the start" "mean power of the jets"; do
	has_text "$T/r.pdf" "$title"
done
# Each page carries its number.
has_text "$T/r.pdf" "page 9 of 9"
expect_err "wrote $T/r.pdf (9 pages)"
for f in summary fig06_layout fig06_trajectories releases fig07_radial fig08_radial_steps \
	fig09_positions fig09_x_histogram fig09_y_histogram fig10_butterfly table1_interactions \
	fig11_spectra energy; do
	expect_file "$T/data/$f.tsv"
done
end

begin "report/data: J and its components are evaluate's for the same settings"
ev=$("$PLENUM" evaluate "$D" --releases 8 --json 2>/dev/null)
[ -n "$ev" ] || fail "plenum evaluate --json gave nothing"
for k in objective coverage entropy lyapunov zero_one chaotic_fraction free_swing_fraction \
	plenum_pressure_pa releases seed; do
	a=$(key "$T/data/summary.tsv" "$k")
	b=$(json "$ev" "$k")
	[ -n "$a" ] && [ "$a" = "$b" ] || fail "$k: report $a, evaluate $b"
done
[ "$(key "$T/data/summary.tsv" eval_dt)" = "$(json "$ev" dt_s)" ] || fail "dt differs"
[ "$(key "$T/data/summary.tsv" eval_duration)" = "$(json "$ev" duration_s)" ] || fail "duration differs"
# The J shown on the summary page is the same number.
j=$(awk -v j="$(key "$T/data/summary.tsv" objective)" 'BEGIN { printf "%.4f", j }')
pdftotext -f 1 -l 1 -layout "$T/r.pdf" - | grep -q "J (objective) *$j" || fail "page 1 lacks J $j"
# Another seed is another release set: another J, again evaluate's.
run report "$D" -o "$T/r5.pdf" $SHORT --seed 5 --data "$T/data5"
expect_status 0
ev5=$("$PLENUM" evaluate "$D" --releases 8 --seed 5 --json 2>/dev/null)
[ "$(key "$T/data5/summary.tsv" objective)" = "$(json "$ev5" objective)" ] || fail "seed 5: J differs"
[ "$(key "$T/data5/summary.tsv" objective)" != "$(key "$T/data/summary.tsv" objective)" ] ||
	fail "seed 5 gave the same J as seed 1"
# The paper's model at its own 50 ms step, in both.
run report "$D" -o "$T/rp.pdf" $SHORT --model paper --data "$T/datap"
expect_status 0
evp=$("$PLENUM" evaluate "$D" --releases 8 --model paper --json 2>/dev/null)
for k in objective lyapunov coverage; do
	[ "$(key "$T/datap/summary.tsv" "$k")" = "$(json "$evp" "$k")" ] || fail "model paper: $k differs"
done
[ "$(key "$T/datap/summary.tsv" dt)" = 0.05 ] || fail "model paper: dt $(key "$T/datap/summary.tsv" dt)"
end

begin "report/data: the figures' data agree with the summary"
S=$T/data/summary.tsv
# Fig. 9: the normal fits are the mean and standard deviation of the
# exported samples (20 of them: 1000 s every 50 s).
awk -F '\t' -v xm="$(key "$S" x_mean)" -v xs="$(key "$S" x_sd)" -v ym="$(key "$S" y_mean)" \
	-v ys="$(key "$S" y_sd)" -v n="$(key "$S" long_samples)" '
	NR > 1 { k++; sx += $2; sy += $3; qx += $2 * $2; qy += $3 * $3 }
	END {
		mx = sx / k; my = sy / k
		dx = sqrt(qx / k - mx * mx); dy = sqrt(qy / k - my * my)
		bad = k != 20 || k != n || (mx - xm)^2 > 1e-18 || (my - ym)^2 > 1e-18 ||
		      (dx - xs)^2 > 1e-16 || (dy - ys)^2 > 1e-16
		if (bad) printf "k %d n %d x %g/%g sd %g/%g y %g/%g sd %g/%g\n", k, n, mx, xm, dx, xs, my, ym, dy, ys
		exit bad }' "$T/data/fig09_positions.tsv" || fail "fig. 9 fits differ from the samples"
# Fig. 9 histograms hold every sample.
[ "$(awk -F '\t' 'NR > 1 { s += $3 } END { print s }' "$T/data/fig09_x_histogram.tsv")" = 20 ] ||
	fail "the x histogram does not hold 20 samples"
# Fig. 8: 60 s every 0.05 s gives 1200 steps of r.
[ "$(awk -F '\t' 'NR > 1 { s += $3 } END { print s }' "$T/data/fig08_radial_steps.tsv")" = 1200 ] ||
	fail "fig. 8 does not hold 1200 steps"
# Fig. 7: r each second, 0 to 60 s.
[ "$(awk 'END { print NR - 1 }' "$T/data/fig07_radial.tsv")" = 61 ] || fail "fig. 7 rows"
# Fig. 10: the divergence is the first sample farther apart than 1 cm.
t=$(awk -F '\t' 'NR > 1 && $4 > 0.01 { print $1; exit }' "$T/data/fig10_butterfly.tsv")
[ -n "$t" ] && [ "$t" = "$(key "$S" divergence)" ] || fail "divergence: data $t, summary $(key "$S" divergence)"
near "$t" 0 60 || fail "no divergence within 60 s"
# Table I: the entries before the divergence are counted in the summary.
[ "$(awk -F '\t' '$1 == "a" && $2 == "enter" && $7 == 1' "$T/data/table1_interactions.tsv" | wc -l)" \
	-eq "$(key "$S" entries_a)" ] || fail "start A's entries differ"
# Fig. 11: the dominant period of each portion is its spectrum's peak
# (to the bin; the summary refines it between bins).
awk -F '\t' 'NR == FNR { if ($1 ~ /^period_/) p[substr($1, 8)] = $2; next }
	FNR > 1 && $4 > 0 && $5 > best[$1] { best[$1] = $5; f[$1] = $4; df = $4 - last; }
	FNR > 1 { last = $4 }
	END { for (k = 1; k <= 4; k++) { tol = 0.6 * df
		if (!(k in p) || (1 / p[k] - f[k])^2 > tol * tol) { print k, p[k], f[k]; exit 1 } } }' \
	"$S" "$T/data/fig11_spectra.tsv" || fail "fig. 11 periods differ from the spectra's peaks"
# The energy budget: 60 s every 0.05 s, the start included; undamped, so the
# damping takes nothing; the jets' work less the damping's is the change of
# the pendulum's own energy (to 1e-4 of it), and the summary's balance is
# that change over the run's 60 s.
awk -F '\t' -v bal="$(key "$S" power_balance)" -v dmp="$(key "$S" mean_damping_power)" '
	NR == 2 { o0 = $3 } NR > 1 { n++; if ($5 != 0 || $7 != 0) bad = "p_damping " $5 }
	END { d = ($3 - o0) - ($6 - $7); if (d < 0) d = -d
		if (d > 1e-4 * o0) bad = "own energy " $3 - o0 ", work " $6 - $7
		d = bal * 60 - ($6 - $7); if (d < 0) d = -d
		if (d > 1e-9 * o0) bad = "balance " bal " W over 60 s, work " $6 - $7 " J"
		if (n != 1201 || dmp != 0) bad = bad " rows " n " damping " dmp
		if (bad) { print bad; exit 1 } }' "$T/data/energy.tsv" || fail "energy.tsv disagrees with itself or the summary"
# The holes of fig. 6 are the design's.
[ "$(awk 'END { print NR - 1 }' "$T/data/fig06_layout.tsv")" = 20 ] || fail "fig. 6 holes"
end

begin "report/determinism: the same bytes on 1 and 2 threads"
run report "$D" -o "$T/t1.pdf" $SHORT --threads 1 --data "$T/d1"
expect_status 0
run report "$D" -o "$T/t2.pdf" $SHORT --threads 2 --data "$T/d2"
expect_status 0
cmp -s "$T/t1.pdf" "$T/t2.pdf" || fail "the PDFs differ"
cmp -s "$T/t1.pdf" "$T/r.pdf" || fail "the PDF differs from the first run"
diff -r "$T/d1" "$T/d2" > /dev/null || fail "the data differ"
end

begin "report/date: the design's, else SOURCE_DATE_EPOCH's, else none"
pdfinfo "$T/r.pdf" | grep -q '^CreationDate: .*Dec 14 .*2026' || fail "$(pdfinfo "$T/r.pdf" | grep Creation)"
"$PLENUM" convert "$D" -o "$T/nodate.tsv" 2> /dev/null
run report "$T/nodate.tsv" -o "$T/n.pdf" $SHORT
expect_status 0
pdfinfo "$T/n.pdf" | grep -q CreationDate && fail "a date without one to give"
SOURCE_DATE_EPOCH=1700000000 "$PLENUM" report "$T/nodate.tsv" -o "$T/e.pdf" $SHORT 2> /dev/null
pdfinfo "$T/e.pdf" | grep -q '^CreationDate: .*Nov 14 22:13:20 2023' ||
	fail "SOURCE_DATE_EPOCH: $(pdfinfo "$T/e.pdf" | grep Creation)"
# The date is the only difference.
SOURCE_DATE_EPOCH=1700000000 "$PLENUM" report "$T/nodate.tsv" -o "$T/e2.pdf" $SHORT 2> /dev/null
cmp -s "$T/e.pdf" "$T/e2.pdf" || fail "two runs with SOURCE_DATE_EPOCH differ"
run report "$D" -o "$T/bad.pdf" $SHORT
SOURCE_DATE_EPOCH=yesterday "$PLENUM" report "$D" -o "$T/bad.pdf" $SHORT 2> "$T/err"
[ $? -eq 1 ] || fail "SOURCE_DATE_EPOCH=yesterday accepted"
end

begin "report/paper: a4 pages"
run report "$D" -o "$T/a4.pdf" $SHORT --paper a4
expect_status 0
size "$T/a4.pdf" | grep -q '^595.276 x 841.89 pts (A4)' || fail "page size: $(size "$T/a4.pdf")"
[ "$(pages "$T/a4.pdf")" = 9 ] || fail "a4 pages: $(pages "$T/a4.pdf"), expected 9"
end

begin "report/stdout: -o - writes the PDF to standard output"
run report "$D" -o - $SHORT
expect_status 0
head -c 5 "$T/out" | grep -q '%PDF-' || fail "stdout is not a PDF"
end

# A tracked run as `plenum track` writes it, made from a simulation: every
# 0.5 s, 4 px per mm, every 37th frame missing.
"$PLENUM" simulate "$D" --start 30mm,20mm --duration 400s --sample 0.5s -o "$T/sim.csv" 2> /dev/null
awk -F, 'NR == 1 { print "frame,t,x_px,y_px,r_px,x_mm,y_mm,r_mm,status"; next }
	NR % 37 == 0 { printf "%d,%s,,,,,,,missing:no-blob\n", NR - 1, $1; next }
	{ printf "%d,%s,%.3f,%.3f,%.3f,%.4f,%.4f,%.4f,ok\n", NR - 1, $1, $2 * 4000, $3 * 4000,
	  $4 * 4000, $2 * 1000, $3 * 1000, $4 * 1000 }' "$T/sim.csv" > "$T/track.csv"
cut -d, -f1-5,9 "$T/track.csv" > "$T/track-px.csv"

begin "report/track: figs. 3 and 4 and the histograms of a tracked run"
run report --track "$T/track.csv" -o "$T/tr.pdf" --data "$T/tdata"
expect_status 0
[ "$(pages "$T/tr.pdf")" = 4 ] || fail "pages: $(pages "$T/tr.pdf"), expected 4"
for title in "Tracked run: summary" "Tip positions from the rest position" "Fig. 3: the tip at each frame" \
	"Radial deviation against time" "Fig. 4: radial deviation over the whole run" \
	"Fig. 4: radial deviation from" "Histograms of the tracked positions" "x-positions" \
	"Differences in radial position between frames"; do
	has_text "$T/tr.pdf" "$title"
done
expect_err "track.csv: 780 positions, 21 missing"
[ "$(key "$T/tdata/summary.tsv" positions)" = 780 ] || fail "positions"
# The track's own statistics, recomputed from the exported positions.
awk -F '\t' -v m="$(key "$T/tdata/summary.tsv" mean_r)" -v x="$(key "$T/tdata/summary.tsv" max_r)" '
	NR > 1 { k++; s += $3; if ($3 > mx) mx = $3 }
	END { bad = (s / k - m)^2 > 1e-18 || mx != x; if (bad) print s / k, m, mx, x; exit bad }' \
	"$T/tdata/fig04_radial.tsv" || fail "mean or largest r differs from the data"
pdfinfo "$T/tr.pdf" | grep -q CreationDate && fail "a track alone has no date to give"
# Pixels only: the same pages in px.
run report --track "$T/track-px.csv" -o "$T/trpx.pdf"
expect_status 0
has_text "$T/trpx.pdf" "x (px)"
end

# `plenum track` gives offsets from the mean position by default: the fits'
# means are then 1e-16 or so, once printed as "-1.39e-16", which pushed the
# half-width legends out of their frames and clipped their swatches.
awk -F, 'NR == FNR { if (FNR > 1 && $NF == "ok") { k++; sx += $6; sy += $7 } next }
	FNR == 1 { print; next }
	$NF != "ok" { print; next }
	{ printf "%s,%s,%s,%s,%s,%.17g,%.17g,%s,ok\n", $1, $2, $3, $4, $5, $6 - sx / k, $7 - sy / k, $8 }' \
	"$T/track.csv" "$T/track.csv" > "$T/track-centred.csv"

begin "report/track: legends of offsets about their mean stay in their frames"
run report --track "$T/track-centred.csv" -o "$T/tc.pdf"
expect_status 0
pdftotext -f 4 -l 4 "$T/tc.pdf" - | grep -q "e-1[0-9]" && fail "a mean of order 1e-16 printed as such"
pdftotext -f 4 -l 4 -layout "$T/tc.pdf" - | grep -q "mean 0.0, sd" || fail "no mean 0.0 in the legends"
msg=$(legend_inside "$T/tc.pdf" 4) || fail "page 4: $msg"
msg=$(legend_inside "$T/tr.pdf" 4) || fail "tr.pdf page 4: $msg"
end

begin "report/track: measured against simulated radial distance"
run report "$D" --track "$T/track.csv" -o "$T/td.pdf" --duration 300s --data "$T/tddata"
expect_status 0
[ "$(pages "$T/td.pdf")" = 6 ] || fail "pages: $(pages "$T/td.pdf"), expected 6"
has_text "$T/td.pdf" "Measured and simulated radial distance"
has_text "$T/td.pdf" "Radial distance: the tracked run and the simulation"
has_text "$T/td.pdf" "Kolmogorov-Smirnov"
has_text "$T/td.pdf" "Summary: chaotic coverage and parameters"
expect_err "Kolmogorov-Smirnov D"
S=$T/tddata/summary.tsv
# The two-sample statistic, recomputed from the exported samples: the
# largest gap between the empirical distribution functions.
awk -F '\t' 'NR > 1 { print $3 "\tm" }' "$T/tddata/fig04_radial.tsv" > "$T/both"
awk -F '\t' 'NR > 1 { print $4 "\ts" }' "$T/tddata/compare_simulated.tsv" >> "$T/both"
na=$(awk 'END { print NR - 1 }' "$T/tddata/fig04_radial.tsv")
nb=$(awk 'END { print NR - 1 }' "$T/tddata/compare_simulated.tsv")
[ "$nb" = 600 ] || fail "simulated samples: $nb, expected 600 (300 s every 0.5 s)"
d=$(sort -g "$T/both" | awk -F '\t' -v na="$na" -v nb="$nb" '
	{ if (NR > 1 && $1 != last) { g = a / na - b / nb; if (g < 0) g = -g; if (g > d) d = g }
	  if ($2 == "m") a++; else b++; last = $1 }
	END { g = a / na - b / nb; if (g < 0) g = -g; if (g > d) d = g; printf "%.12f\n", d }')
near "$d" "$(key "$S" ks_d)" 1e-9 || fail "KS D: awk $d, report $(key "$S" ks_d)"
near "$(key "$S" ks_d)" 0.5 0.5 || fail "D outside [0, 1]"
# Both histograms hold their samples.
awk -F '\t' -v na="$na" -v nb="$nb" 'NR > 1 { a += $3; b += $4 } END { exit !(a == na && b == nb) }' \
	"$T/tddata/compare_radial.tsv" || fail "the comparison's histograms lose samples"
# Its J is the design's, as evaluate gives it.
[ "$(key "$S" objective)" = "$(json "$("$PLENUM" evaluate "$D" --json 2>/dev/null)" objective)" ] ||
	fail "J differs from evaluate's"
end

begin "report/refusals: usage errors, bad input, nothing written"
run report "$D"
expect_status 2
expect_err "no output given"
run report -o "$T/x.pdf"
expect_status 2
run report "$D" -o "$T/x.png"
expect_status 2
expect_err "a report is a PDF"
run report "$D" -o "$T/x.pdf" --paper a3
expect_status 2
run report "$D" -o "$T/x.pdf" --long 10s
expect_status 2
run report "$D" -o "$T/x.pdf" --duration 5
expect_status 2
run report "$D" -o "$T/x.pdf" --releases 0
expect_status 2
run report "$D" "$D" -o "$T/x.pdf"
expect_status 2
run report "$D" -o "$T/x.pdf" --bogus
expect_status 2
expect_no_file "$T/x.pdf"
run report "$T/missing.xml" -o "$T/x.pdf"
expect_status 1
expect_no_file "$T/x.pdf"
printf 'frame,t,x_px\n1,0,3\n' > "$T/bad.csv"
run report --track "$T/bad.csv" -o "$T/x.pdf"
expect_status 1
expect_err "bad.csv:1: not a table of \`plenum track\`"
expect_no_file "$T/x.pdf"
sed '5s/^\([^,]*,[^,]*,\)[^,]*/\1oops/' "$T/track.csv" > "$T/bad2.csv"
run report --track "$T/bad2.csv" -o "$T/x.pdf"
expect_status 1
expect_err "bad2.csv:5: x_px 'oops' is not a number"
run report "$D" --track "$T/track-px.csv" -o "$T/x.pdf"
expect_status 1
expect_err "--scale or --calibrate"
expect_no_file "$T/x.pdf"
# An old output stays as it was when a run fails.
cp "$T/tr.pdf" "$T/keep.pdf"
run report --track "$T/bad.csv" -o "$T/keep.pdf"
expect_status 1
cmp -s "$T/tr.pdf" "$T/keep.pdf" || fail "a failed run changed its output"
ls "$T" | grep -q '\.tmp' && fail "temporary files left behind"
end

begin "report/invalid: reported all the same, exit status 1"
# Hole 2 moved onto hole 1.
sed 's/<hole id="2" x="[^"]*" y="[^"]*"/<hole id="2" x="-21.44667085423202mm" y="31.794760662755674mm"/' \
	"$D" > "$T/invalid.xml"
run report "$T/invalid.xml" -o "$T/inv.pdf" $SHORT --data "$T/idata"
expect_status 1
expect_err "invalid design"
expect_file "$T/inv.pdf"
has_text "$T/inv.pdf" "Invalid:"
[ "$(key "$T/idata/summary.tsv" valid)" = 0 ] || fail "summary.tsv says valid"
end

begin "report/help"
run report --help
expect_status 0
expect_out "usage: plenum report DESIGN -o OUT.pdf"
expect_out "--track RUN.csv"
expect_out "SOURCE_DATE_EPOCH"
end
