#!/bin/sh
# tests/bench/study.sh PLENUM MPI_PLENUM: the benchmark of `plenum study`
# (make bench-study).  One study (the hole counts HOLES, each cell RANDOM_LAYOUTS
# random layouts and SEEDS optimisations of EVALS evaluations, RELEASES
# releases x DURATION) runs on 1 and 2 MPI ranks of one thread each, and
# without MPI on 1 and 2 threads, each REPEAT times (3; the shortest wall
# time counts); it prints cells and evaluations per
# second, the parallel efficiency of 2 ranks and checks that all four
# folders hold the same bytes.  Then the cost of one evaluation at 8, 24
# and 40 holes (the study's random layouts, one thread), and the
# communication per task: a study of tiny tasks on 2 ranks against the
# same without MPI, and the bytes a cell's results take.  The figures feed
# docs/study.md's estimate.
set -eu
plenum=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
mpiplenum=$(cd "$(dirname "$2")" && pwd)/$(basename "$2")
root=$(cd "$(dirname "$0")/../.." && pwd)
cd "$root"
HOLES=${HOLES:-"12 20 28 36"}
RANDOM_N=${RANDOM_LAYOUTS:-6}
SEEDS=${SEEDS:-2}
EVALS=${EVALS:-40}
RELEASES=${RELEASES:-32}
DURATION=${DURATION:-30s}
OUTDIR=${OUTDIR:-build/bench-study}
REPEAT=${REPEAT:-3}
if [ "$(id -u)" = 0 ]; then
	export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fi
rm -rf "$OUTDIR"
mkdir -p "$OUTDIR"
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | sed 's/.*: //'); load before: $(cut -d' ' -f1-3 /proc/loadavg)" >&2

# spec FILE HOLES RANDOM SEEDS EVALS RELEASES DURATION
spec() {
	cat > "$1" <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<study xmlns="urn:plenum:study:1" name="bench">
  <base design="$root/designs/default.xml"/>
  <axes><holes values="$2"/></axes>
  <cell random="$3" seeds="$4" evaluations="$5"/>
  <evaluation releases="$6" duration="$7"/>
</study>
EOF
}

# timed NAME CMD...: runs CMD REPEAT times (its output folder, the
# argument after -o, removed before each) and prints the shortest wall
# time in seconds: on a shared machine the shortest is the least disturbed.
timed() {
	name=$1
	shift
	dir=""
	prev=""
	for a in "$@"; do
		[ "$prev" = "-o" ] && dir=$a
		prev=$a
	done
	best=""
	k=0
	while [ $k -lt "$REPEAT" ]; do
		[ -n "$dir" ] && [ "${KEEP:-0}" != 1 ] && rm -rf "$dir"
		t0=$(date +%s.%N)
		"$@" > "$OUTDIR/$name.out" 2> "$OUTDIR/$name.err" < /dev/null
		t1=$(date +%s.%N)
		best=$(awk -v a="$t0" -v b="$t1" -v m="$best" 'BEGIN { d = b - a; if (m != "" && m < d) d = m; printf "%.3f", d }')
		k=$((k + 1))
	done
	echo "$best"
}

# evaluations DIR: the evaluations the study in DIR made.
evaluations() { awk -F'\t' 'NR > 1 { s += $NF } END { print s }' "$1/summary.tsv"; }

spec "$OUTDIR/main.xml" "$HOLES" "$RANDOM_N" "$SEEDS" "$EVALS" "$RELEASES" "$DURATION"
cells=$(echo $HOLES | wc -w)
echo "plenum study benchmark: $cells cells (holes $HOLES), $RANDOM_N random layouts and $SEEDS" \
	"optimisations of $EVALS evaluations each, $RELEASES releases x $DURATION" >&2
s_t1=$(timed t1 "$plenum" study "$OUTDIR/main.xml" -o "$OUTDIR/t1" --threads 1 --quiet)
s_t2=$(timed t2 "$plenum" study "$OUTDIR/main.xml" -o "$OUTDIR/t2" --threads 2 --quiet)
s_r1=$(timed r1 mpirun --oversubscribe -n 1 "$mpiplenum" study "$OUTDIR/main.xml" -o "$OUTDIR/r1" --threads 1 --quiet)
s_r2=$(timed r2 mpirun --oversubscribe -n 2 "$mpiplenum" study "$OUTDIR/main.xml" -o "$OUTDIR/r2" --threads 1 --quiet)
same=yes
for d in t2 r1 r2; do
	for f in $(cd "$OUTDIR/t1" && find . -type f); do
		cmp -s "$OUTDIR/t1/$f" "$OUTDIR/$d/$f" || same=no
	done
done
ev=$(evaluations "$OUTDIR/t1")

echo
echo "| run | wall time (s) | cells/s | evaluations/s |"
echo "| --- | --- | --- | --- |"
for r in "no MPI, 1 thread:$s_t1" "no MPI, 2 threads:$s_t2" "mpirun -n 1, 1 thread:$s_r1" "mpirun -n 2, 1 thread each:$s_r2"; do
	name=${r%%:*}
	s=${r##*:}
	awk -v n="$name" -v s="$s" -v c="$cells" -v e="$ev" \
		'BEGIN { printf "| %s | %.2f | %.3f | %.1f |\n", n, s, c / s, e / s }'
done
echo
awk -v a="$s_r1" -v b="$s_r2" 'BEGIN { printf "parallel efficiency of 2 ranks: %.2f (speed-up %.2f on 2 cores)\n", a / b / 2, a / b }'
awk -v a="$s_t1" -v b="$s_t2" 'BEGIN { printf "parallel efficiency of 2 threads without MPI: %.2f\n", a / b / 2 }'
echo "all four runs wrote the same bytes: $same ($ev evaluations)"

# The cost of one evaluation against the hole count, one thread, the
# default release set (128 releases x 30 s), in CPU seconds (the children's
# user time that the shell's `times` reports), which a busy machine
# inflates less than wall time.
echo
echo "| holes | CPU seconds per evaluation (128 releases x 30 s, 1 thread) |"
echo "| --- | --- |"
costs=""
for n in 8 24 40; do
	spec "$OUTDIR/cost$n.xml" "$n" 8 0 1 128 30s
	cpu=$(sh -c '"$1" study "$2" -o "$3" --threads 1 --quiet > /dev/null; times' sh "$plenum" \
		"$OUTDIR/cost$n.xml" "$OUTDIR/cost$n" | sed -n 2p | awk '{ split($1, u, "m"); sub("s", "", u[2]); print u[1] * 60 + u[2] }')
	awk -v n="$n" -v s="$cpu" 'BEGIN { printf "| %d | %.4f |\n", n, s / 8 }'
	costs="$costs $(awk -v s="$cpu" 'BEGIN { printf "%.6f", s / 8 }')"
done

# Communication: 400 tasks of about a millisecond on 2 ranks against
# the same on one process; the difference per task is what a task costs
# in messages and polling.
spec "$OUTDIR/tiny.xml" 8 400 0 1 1 10s
s_a=$(timed tiny1 "$plenum" study "$OUTDIR/tiny.xml" -o "$OUTDIR/tiny1" --threads 1 --quiet)
s_b=$(timed tiny2 mpirun --oversubscribe -n 2 "$mpiplenum" study "$OUTDIR/tiny.xml" -o "$OUTDIR/tiny2" --threads 1 --quiet)
cmp -s "$OUTDIR/tiny1/summary.tsv" "$OUTDIR/tiny2/summary.tsv" || echo "tiny study: the two runs differ" >&2
# mpirun's start-up and the end: the same study again, every cell kept.
KEEP=1
s_c=$(timed tiny3 mpirun --oversubscribe -n 2 "$mpiplenum" study "$OUTDIR/tiny.xml" -o "$OUTDIR/tiny2" --threads 1 --quiet)
KEEP=0
echo
awk -v a="$s_a" -v b="$s_b" -v c="$s_c" 'BEGIN { printf "400 tasks of 1 release x 10 s: %.2f s alone, %.2f s on 2 ranks, of which %.2f s start mpirun and end it (a rerun that keeps every cell): %.2f ms a task on 2 ranks\n", a, b, c, (b - c) / 400 * 1000 }'
# A cell's results as they travel: one record per task (a row, and a
# design for an optimisation); the cell's files hold the same bytes.
bytes=$(cat "$OUTDIR/t1/cells"/*.tsv "$OUTDIR/t1/cells"/*.xml | wc -c)
awk -v b="$bytes" -v c="$cells" -v t=$((RANDOM_N + SEEDS)) \
	'BEGIN { printf "results per cell: %.0f bytes in %d messages (and %d task messages of 16 bytes)\n", b / c, t, t }'

# The full study of docs/study.md (hole counts 8-40 in steps of 8, four
# spacings, three drill budgets: 60 cells, each 10 optimisations of 2000
# evaluations and their two re-scores, and 100 random layouts), its tasks
# handed in the runner's order to whichever rank is free first, each
# evaluation costing the measured CPU time at its hole count (linear
# between 8, 24 and 40), a rank of t threads running one t * e(t) times
# faster (e = 1, 0.95, 0.9, 0.8 for 1, 2, 4, 8 threads), every task costing
# the measured communication on top.
comm=$(awk -v a="$s_a" -v b="$s_b" -v c="$s_c" 'BEGIN { d = (b - c) / 400; if (d < 0) d = 0; print d }')
echo
echo "| cores | ranks x threads | estimated wall time of the full study |"
echo "| --- | --- | --- |"
for cfg in 1:1 64:1 64:2 1024:1 1024:8; do
	echo "$costs" | awk -v cores=${cfg%%:*} -v t=${cfg##*:} -v comm="$comm" '
	function c(n) { return n <= 24 ? c8 + (c24 - c8) * (n - 8) / 16 : c24 + (c40 - c24) * (n - 24) / 16 }
	function clock(s) { return s >= 3600 ? sprintf("%.1f h", s / 3600) : sprintf("%.0f min", s / 60) }
	{ c8 = $1; c24 = $2; c40 = $3 }
	END {
		e[1] = 1; e[2] = 0.95; e[4] = 0.9; e[8] = 0.8
		r = int(cores / t)
		for (k = 0; k < r; k++) free[k] = 0
		for (h = 8; h <= 40; h += 8)
			for (cell = 0; cell < 12; cell++)
				for (j = 0; j < 110; j++) {
					len = (j < 10 ? 2002 : 1) * c(h) / (t * e[t]) + comm
					m = 0
					for (k = 1; k < r; k++) if (free[k] < free[m]) m = k
					free[m] += len
				}
		w = 0
		for (k = 0; k < r; k++) if (free[k] > w) w = free[k]
		printf "| %d | %d x %d | %s (%.0f s) |\n", cores, r, t, clock(w), w
	}'
done
