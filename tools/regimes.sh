#!/bin/sh
# tools/regimes.sh PLENUM [DESIGN...]: scores each DESIGN and N random layouts
# of designs/default.xml (N=50, seeds 1..N: `plenum random --base
# designs/default.xml --seed S`) with --nominal on the held-out release
# stream 7, in the four regimes of docs/objective.md ("Over what is
# unknown"): the supply's stated 3 cfm with the jet coefficient C 0.536
# (the CFD study's, the default), 0.77 (the prior's top) and 1.0 (the
# paper's formula; set by calibrate), and 10 cfm with C 0.536.
# Prints a table: per regime the random layouts' J (min-max, median) and
# each design's J and percentile among them, then the Spearman correlation
# of the random layouts' J between the first regime and each other.
# N, STREAM, RELEASES and KEEP may be set in the environment, and NOMINAL= (empty)
# for a plenum older than --nominal, whose score was the nominal one.
set -eu
plenum=$1
shift
root=$(cd "$(dirname "$0")/.." && pwd)
n=${N:-50}
stream=${STREAM:-7}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/plenum-regimes.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
base=$root/designs/default.xml

# regime NAME FILE: FILE is the base physics of the regime, a calibrated
# copy of the default design (C = k d / (A P phi(d)) for a #32 hole at
# 13 mmH2O: deflections 5.09 mm and 6.70 mm give 0.770 and 1.000).
cp "$base" "$tmp/c054.xml"
"$plenum" calibrate "$base" --drill '#32' --pressure 13mmH2O --deflection 5.09mm \
	-o "$tmp/c077.xml" 2>/dev/null
"$plenum" calibrate "$base" --drill '#32' --pressure 13mmH2O --deflection 6.70mm \
	-o "$tmp/c100.xml" 2>/dev/null
sed 's/flow="3cfm"/flow="10cfm"/' "$base" > "$tmp/f10.xml"

# with_holes PHYSICS LAYOUT OUT: LAYOUT's holes in PHYSICS's design.
with_holes() {
	awk -v lay="$2" '
		BEGIN { while ((getline l < lay) > 0) if (l ~ /<hole /) holes = holes l "\n" }
		/<holes>/ { print; printf "%s", holes; skip = 1; next }
		/<\/holes>/ { skip = 0 }
		!skip { print }' "$1" > "$3"
}

i=1
while [ "$i" -le "$n" ]; do
	"$plenum" random --base "$base" --seed "$i" -o "$tmp/r$i.xml" 2>/dev/null
	i=$((i + 1))
done

score() { # PHYSICS LAYOUT: the nominal J on the held-out stream
	with_holes "$1" "$2" "$tmp/x.xml"
	"$plenum" evaluate ${NOMINAL---nominal} --stream "$stream" ${RELEASES:+--releases "$RELEASES"} \
		--json "$tmp/x.xml" | sed -n 's/.*"objective":\([0-9.e+-]*\).*/\1/p'
}

for reg in c054 c077 c100 f10; do
	: > "$tmp/$reg.j"
	i=1
	while [ "$i" -le "$n" ]; do
		score "$tmp/$reg.xml" "$tmp/r$i.xml" >> "$tmp/$reg.j"
		i=$((i + 1))
	done
	: > "$tmp/$reg.d"
	for d in "$@"; do
		score "$tmp/$reg.xml" "$d" >> "$tmp/$reg.d"
	done
done

# KEEP=DIR keeps each regime's J of the random layouts, one a line.
[ -z "${KEEP:-}" ] || { mkdir -p "$KEEP"; for reg in c054 c077 c100 f10; do cp "$tmp/$reg.j" "$KEEP/"; done; }

label() {
	case $1 in
	c054) echo "3 cfm, C 0.536" ;; c077) echo "3 cfm, C 0.77" ;;
	c100) echo "3 cfm, C 1.0" ;; f10) echo "10 cfm, C 0.536" ;;
	esac
}

printf '| regime | %d random layouts: J (median) |' "$n"
for d in "$@"; do printf ' %s: J, percentile |' "$(basename "$d" .xml)"; done
printf '\n| --- | --- |'
for d in "$@"; do printf ' --- |'; done
printf '\n'
for reg in c054 c077 c100 f10; do
	sort -g "$tmp/$reg.j" > "$tmp/$reg.s"
	printf '| %s | %s |' "$(label $reg)" "$(awk '{ v[NR] = $1 } END {
		m = NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2
		printf "%.3f-%.3f (%.3f)", v[1], v[NR], m }' "$tmp/$reg.s")"
	k=1
	for d in "$@"; do
		j=$(sed -n "${k}p" "$tmp/$reg.d")
		printf ' %s |' "$(awk -v j="$j" '{ below += $1 < j; tied += $1 == j } END {
			printf "%.3f, %.0fth", j, 100 * (below + tied / 2) / NR }' "$tmp/$reg.j")"
		k=$((k + 1))
	done
	printf '\n'
done

# Spearman's rho of two columns of numbers (ties get their mean rank).
spearman() {
	paste "$1" "$2" | awk '
		{ a[NR] = $1; b[NR] = $2 }
		END {
			n = NR
			for (i = 1; i <= n; i++) {
				lo = 0; eq = 0; lb = 0; eb = 0
				for (j = 1; j <= n; j++) {
					lo += a[j] < a[i]; eq += a[j] == a[i]
					lb += b[j] < b[i]; eb += b[j] == b[i]
				}
				ra[i] = lo + (eq + 1) / 2; rb[i] = lb + (eb + 1) / 2
				ma += ra[i] / n; mb += rb[i] / n
			}
			for (i = 1; i <= n; i++) {
				s += (ra[i] - ma) * (rb[i] - mb)
				sa += (ra[i] - ma) ^ 2; sb += (rb[i] - mb) ^ 2
			}
			printf "%.2f", s / sqrt(sa * sb)
		}'
}
printf '\nSpearman of the random layouts'"'"' J against 3 cfm, C 0.536:'
for reg in c077 c100 f10; do
	printf ' %s %s;' "$(label $reg)" "$(spearman "$tmp/c054.j" "$tmp/$reg.j")"
done
printf '\n'
