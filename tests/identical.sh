#!/bin/sh
# tests/identical.sh BASE [PLENUM]: proves that a change of structure changed
# no output.  Builds the commit BASE from git into a temporary folder, runs
# the same commands on every bundled design with BASE's plenum and with
# PLENUM (default build/plenum, the work tree's), and compares the files
# byte for byte: evaluate --json, simulate (tsv, txt, png), template (pdf,
# svg, png), gcode in every dialect, convert (xml, tsv) and report (the PDF
# and its --data tables, for a design and for a tracked run).  Prints one
# line per file that differs and exits 1 if any does; exits 0 saying how
# many files matched.
#
#   sh tests/identical.sh 4f53b51          # main's tree against 4f53b51
set -eu
if [ $# -lt 1 ]; then
	echo "usage: sh tests/identical.sh BASE [PLENUM]" >&2
	exit 1
fi
base=$1
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
head=${2:-build/plenum}
[ -x "$head" ] || { echo "identical.sh: $head is not built (run make)" >&2; exit 1; }
head=$(cd "$(dirname "$head")" && pwd)/$(basename "$head")
git rev-parse --verify --quiet "$base^{commit}" > /dev/null ||
	{ echo "identical.sh: '$base' is not a commit of this repository" >&2; exit 1; }

tmp=$(mktemp -d "${TMPDIR:-/tmp}/plenum-identical.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
mkdir "$tmp/src"
git archive "$base" | tar -x -C "$tmp/src"
echo "identical.sh: building $base" >&2
make -s -C "$tmp/src" -j2 build/plenum > "$tmp/build.log" 2>&1 ||
	{ tail -n 20 "$tmp/build.log" >&2; echo "identical.sh: $base does not build" >&2; exit 1; }

# outputs PLENUM DIR: every compared output of PLENUM, into DIR.
outputs() {
	p=$1 o=$2
	mkdir -p "$o"
	for f in designs/*.xml; do
		d=$(basename "$f" .xml)
		"$p" evaluate "$f" --json --threads 1 > "$o/$d.evaluate.json"
		for x in tsv txt png; do
			"$p" simulate "$f" --start 20mm,-30mm --duration 20s -o "$o/$d.simulate.$x" 2> /dev/null
		done
		for x in pdf svg png; do
			"$p" template "$f" -o "$o/$d.template.$x" 2> /dev/null
		done
		for g in linuxcnc grbl generic; do
			"$p" gcode "$f" --dialect "$g" -o "$o/$d.$g.ngc" 2> /dev/null
		done
		for x in xml tsv; do
			"$p" convert "$f" -o "$o/$d.convert.$x"
		done
		"$p" report "$f" --duration 20s --long 100s --data "$o/$d.report" \
			-o "$o/$d.report.pdf" 2> /dev/null
	done
	"$p" report --track "$tmp/track.csv" --data "$o/track.report" -o "$o/track.report.pdf" 2> /dev/null
	"$p" report designs/small.xml --track "$tmp/track.csv" --duration 100s \
		-o "$o/track-small.report.pdf" 2> /dev/null
}
# A tracked run as `plenum track` writes it, from a simulation (every 0.5 s,
# 4 px per mm, every 37th frame missing), the same file for both.
"$tmp/src/build/plenum" simulate designs/small.xml --start 30mm,20mm --duration 400s --sample 0.5s \
	-o "$tmp/track-sim.csv" 2> /dev/null
awk -F, 'NR == 1 { print "frame,t,x_px,y_px,r_px,x_mm,y_mm,r_mm,status"; next }
	NR % 37 == 0 { printf "%d,%s,,,,,,,missing:no-blob\n", NR - 1, $1; next }
	{ printf "%d,%s,%.3f,%.3f,%.3f,%.4f,%.4f,%.4f,ok\n", NR - 1, $1, $2 * 4000, $3 * 4000,
	  $4 * 4000, $2 * 1000, $3 * 1000, $4 * 1000 }' "$tmp/track-sim.csv" > "$tmp/track.csv"
echo "identical.sh: running $base's plenum" >&2
outputs "$tmp/src/build/plenum" "$tmp/base"
echo "identical.sh: running $head" >&2
outputs "$head" "$tmp/head"

n=0 bad=0
for f in $(cd "$tmp/base" && find . -type f | sort); do
	n=$((n + 1))
	if ! cmp -s "$tmp/base/$f" "$tmp/head/$f"; then
		echo "differs: ${f#./}"
		bad=$((bad + 1))
	fi
done
for f in $(cd "$tmp/head" && find . -type f | sort); do
	[ -e "$tmp/base/$f" ] || { echo "only in $head: ${f#./}"; bad=$((bad + 1)); }
done
if [ "$bad" -ne 0 ]; then
	echo "identical.sh: $bad of $n files differ from $base"
	exit 1
fi
echo "identical.sh: all $n files byte-identical to $base's"
