#!/bin/sh
# tests/bench/optimise.sh PLENUM: the benchmark of `plenum optimise` (make
# bench-optimise).  On designs/default.xml (the built device, its valve) and
# designs/default-regulated.xml (its layout at a regulated 1500 Pa),
# every algorithm over SEEDS seeds at the same budget of EVALS evaluations
# (RELEASES releases x DURATION each, one thread per run, JOBS runs at a
# time): held-out J (median and interquartile range), the seeds on which it
# beats random search, and the evaluations it needs to reach random
# search's median; then the best of RANDOM_LAYOUTS `plenum random` layouts
# scored the same way (J on release set 0 picks it, set 1 is held out).
# An algorithm written ALG@K runs with --max-drills K: the rows of the
# default algorithm at a budget of 3 drills and of 1 show what fewer tool
# changes cost in J.
# Prints a Markdown table; the runs are kept in OUTDIR, and REUSE=1
# tabulates the runs kept there again without running anything.  RESUME=1
# keeps OUTDIR and runs only the jobs whose result is not there yet (an
# interrupted benchmark goes on where it stopped; each result is written
# whole when its run ends), and refuses a plenum other than the one that
# made the kept runs.
set -eu
plenum=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
root=$(cd "$(dirname "$0")/../.." && pwd)
cd "$root"
EVALS=${EVALS:-400}
RELEASES=${RELEASES:-16}
DURATION=${DURATION:-30s}
SEEDS=${SEEDS:-10}
RANDOM_LAYOUTS=${RANDOM_LAYOUTS:-1000}
JOBS=${JOBS:-2}
OUTDIR=${OUTDIR:-build/bench-optimise}
ALGS=${ALGS:-"isres crs2-lm esch mlsl-lds sbplx cobyla bobyqa random esch@3 esch@1"}
DESIGNS=${DESIGNS:-"default default-regulated"}
eval_opts="--releases $RELEASES --duration $DURATION --threads 1 --quiet"

if [ "${REUSE:-0}" != 1 ]; then
if [ "${RESUME:-0}" = 1 ] && [ -x "$OUTDIR/plenum" ]; then
	# the kept runs and the new ones must come from one build
	cmp -s "$plenum" "$OUTDIR/plenum" || {
		echo "optimise.sh: $plenum is not the plenum that made the runs kept in $OUTDIR; run without RESUME=1 to start again" >&2
		exit 1
	}
else
	rm -rf "$OUTDIR"
	mkdir -p "$OUTDIR"
	# A private copy, so that a rebuild during the hour changes nothing.
	cp "$plenum" "$OUTDIR/plenum"
fi
plenum=$(cd "$OUTDIR" && pwd)/plenum
echo "plenum optimise benchmark: $EVALS evaluations, $RELEASES releases x $DURATION, seeds 1-$SEEDS," >&2
echo "$RANDOM_LAYOUTS random layouts per design, $JOBS runs at a time" >&2

# The job list: "opt DESIGN ALG SEED" and "rnd DESIGN I".
jobs=$OUTDIR/jobs
: > "$jobs"
for d in $DESIGNS; do
	for a in $ALGS; do
		s=1
		while [ "$s" -le "$SEEDS" ]; do
			echo "opt $d $a $s" >> "$jobs"
			s=$((s + 1))
		done
	done
	i=1
	while [ "$i" -le "$RANDOM_LAYOUTS" ]; do
		echo "rnd $d $i" >> "$jobs"
		i=$((i + 1))
	done
done

export plenum OUTDIR EVALS eval_opts
# shellcheck disable=SC2016
xargs -P "$JOBS" -L 1 sh -c '
	set -e
	kind=$0 d=$1
	if [ "$kind" = opt ]; then
		a=$2 s=$3 alg=$2 budget=""
		[ -s "$OUTDIR/$d.$a.$s.xml" ] && exit 0
		t0=$(date +%s)
		case $a in *@*) alg=${a%@*} budget="--max-drills ${a#*@}" ;; esac
		"$plenum" optimise "designs/$d.xml" --algorithm "$alg" $budget --evals "$EVALS" --seed "$s" \
			$eval_opts --log "$OUTDIR/$d.$a.$s.tsv" -o "$OUTDIR/$d.$a.$s.xml" > /dev/null
		echo $(($(date +%s) - t0)) > "$OUTDIR/$d.$a.$s.sec"
	else
		i=$2
		[ -s "$OUTDIR/$d.rnd$i.xml" ] && exit 0
		t0=$(date +%s)
		"$plenum" random --base "designs/$d.xml" -n 20 --seed "$i" -o "$OUTDIR/$d.rnd$i.in.xml" 2> /dev/null
		"$plenum" optimise "$OUTDIR/$d.rnd$i.in.xml" --algorithm random --evals 1 $eval_opts \
			-o "$OUTDIR/$d.rnd$i.xml" > /dev/null
		rm -f "$OUTDIR/$d.rnd$i.in.xml"
		echo $(($(date +%s) - t0)) > "$OUTDIR/$d.rnd$i.sec"
	fi
' < "$jobs"
# the runs' own wall times, added up (so that a benchmark run in pieces
# counts each run once)
cat "$OUTDIR"/*.sec | awk '{ t += $1 } END { print t + 0 }' > "$OUTDIR/seconds"
fi

# provenance FILE ATTR: an attribute of the provenance element.
provenance() { sed -n "s/.*<provenance.* $2=\"\([^\"]*\)\".*/\1/p" "$1"; }

# quantiles: reads numbers, prints "median q1 q3" (linear interpolation).
quantiles() {
	sort -g | awk '{ v[NR] = $1 }
		function q(p,   h, lo) { h = (NR - 1) * p + 1; lo = int(h); return v[lo] + (h - lo) * (v[lo + 1] - v[lo]) }
		END { if (NR == 0) { print "nan nan nan"; exit } v[NR + 1] = v[NR]; printf "%.4f %.4f %.4f\n", q(0.5), q(0.25), q(0.75) }'
}

table=$OUTDIR/table.md
: > "$table"
for d in $DESIGNS; do
	# Random search's median final best J on the search's release set: the
	# target whose first crossing counts the evaluations each run needs.
	target=$(for s in $(seq 1 "$SEEDS"); do provenance "$OUTDIR/$d.random.$s.xml" j-in-sample; done |
		quantiles | cut -d' ' -f1)
	for s in $(seq 1 "$SEEDS"); do
		echo "$s $(provenance "$OUTDIR/$d.random.$s.xml" j-held-out)"
	done > "$OUTDIR/$d.random.held"
	{
		echo "### designs/$d.xml"
		echo
		echo "| algorithm | held-out J, median | IQR | in-sample J, median | beats random search (seeds) | evaluations to reach random search's median |"
		echo "| --- | --- | --- | --- | --- | --- |"
	} >> "$table"
	for a in $ALGS; do
		for s in $(seq 1 "$SEEDS"); do
			echo "$s $(provenance "$OUTDIR/$d.$a.$s.xml" j-held-out)"
		done > "$OUTDIR/$d.$a.held"
		set -- $(cut -d' ' -f2 "$OUTDIR/$d.$a.held" | quantiles)
		med=$1 q1=$2 q3=$3
		ins=$(for s in $(seq 1 "$SEEDS"); do provenance "$OUTDIR/$d.$a.$s.xml" j-in-sample; done |
			quantiles | cut -d' ' -f1)
		wins=$(join "$OUTDIR/$d.$a.held" "$OUTDIR/$d.random.held" | awk '$2 > $3 { n++ } END { print n + 0 }')
		if [ "$a" = random ]; then wins="-"; else wins="$wins of $SEEDS"; fi
		label=$a
		case $a in *@1) label="${a%@*}, at most 1 drill" ;; *@*) label="${a%@*}, at most ${a#*@} drills" ;; esac
		# First evaluation at which the best so far reaches the target; a
		# run that never does counts as beyond the budget.
		reach=$(for s in $(seq 1 "$SEEDS"); do
			awk -v t="$target" -v b="$EVALS" 'NR > 1 && $3 >= t { print $1; found = 1; exit }
				END { if (!found) print b + 1 }' "$OUTDIR/$d.$a.$s.tsv"
		done | quantiles | cut -d' ' -f1)
		reach=$(awk -v r="$reach" -v b="$EVALS" 'BEGIN { if (r > b) print "> " b; else printf "%d\n", r + 0.5 }')
		echo "| $label | $med | $q1-$q3 | $ins | $wins | $reach |" >> "$table"
	done
	# The best of the random layouts by J on the search's set, and its held-out J.
	best=$(for f in "$OUTDIR/$d".rnd*.xml; do
		echo "$(provenance "$f" j-in-sample) $(provenance "$f" j-held-out)"
	done | sort -g -r -k1,1 | head -n 1)
	maxheld=$(for f in "$OUTDIR/$d".rnd*.xml; do provenance "$f" j-held-out; done | sort -g -r | head -n 1)
	printf '\nBest of %s `plenum random` layouts (the one with the highest J on the search'"'"'s release set): held-out J %.4f (J %.4f on the search'"'"'s set); the highest held-out J of any of them %.4f. Random search'"'"'s median J on the search'"'"'s set, the target of the last column: %.4f.\n\n' \
		"$RANDOM_LAYOUTS" "$(echo "$best" | cut -d' ' -f2)" "$(echo "$best" | cut -d' ' -f1)" "$maxheld" "$target" >> "$table"
done
echo "Budget $EVALS evaluations of $RELEASES releases x $DURATION, seeds 1-$SEEDS, one thread per run; the runs took $(cat "$OUTDIR/seconds" 2>/dev/null || echo '?') s, added up over the runs." >> "$table"
cat "$table"
