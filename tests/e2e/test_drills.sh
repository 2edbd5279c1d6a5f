#!/bin/sh
# tests/e2e/test_drills.sh: the drills a maker owns.  --drills and
# --max-drills of random and optimise keep every hole to the list and to at
# most K distinct drills, the written design records both and passes
# `plenum check`, check reports a hole whose drill is off the list or one
# drill too many, metric drills read and write, and bad lists are refused
# with nothing written.
. "$(dirname "$0")/lib.sh"

# distinct FILE: the number of distinct drills FILE's holes use.
distinct() { grep -o 'drill="[^"]*"' "$1" | sort -u | wc -l | tr -d ' '; }
# drills_of FILE: the distinct drills, one a line.
drills_of() { sed -n 's/.*<hole .*drill="\([^"]*\)".*/\1/p' "$1" | sort -u; }

begin optimise_max_drills_3
run optimise --max-drills 3 --evals 80 --releases 3 --duration 10s --quiet -o "$T/o3.xml"
expect_status 0
n=$(distinct "$T/o3.xml")
[ "$n" -ge 1 ] && [ "$n" -le 3 ] || fail "optimise --max-drills 3 wrote $n distinct drills"
[ "$(grep -c '<hole ' "$T/o3.xml")" -eq 20 ] || fail "not 20 holes"
grep -q 'max-drills="3"' "$T/o3.xml" || fail "the design does not record max-drills"
run check "$T/o3.xml"
expect_status 0
# every algorithm keeps the budget, the constrained ones too
for a in isres cobyla crs2-lm random; do
	run optimise --algorithm "$a" --max-drills 2 --evals 40 --releases 3 --duration 10s --quiet \
		-o "$T/o-$a.xml"
	expect_status 0
	n=$(distinct "$T/o-$a.xml")
	[ "$n" -le 2 ] || fail "$a: $n distinct drills with --max-drills 2"
done
end

begin optimise_owned_drills
run optimise --drills '#40,#35,#30,#25' --max-drills 1 --evals 40 --releases 3 --duration 10s \
	--quiet -o "$T/o1.xml"
expect_status 0
[ "$(distinct "$T/o1.xml")" -eq 1 ] || fail "--max-drills 1: $(distinct "$T/o1.xml") drills"
for dr in $(drills_of "$T/o1.xml"); do
	case $dr in '#40' | '#35' | '#30' | '#25') ;; *) fail "drill $dr is not owned" ;; esac
done
grep -q 'drills="#40,#35,#30,#25"' "$T/o1.xml" || fail "the owned list is not recorded"
# metric drills only
run optimise --drills '2.0mm-3.5mm' --max-drills 2 --evals 40 --releases 3 --duration 10s \
	--quiet -o "$T/om.xml"
expect_status 0
for dr in $(drills_of "$T/om.xml"); do
	case $dr in [23].[0-9]mm) ;; *) fail "drill $dr is not a metric drill of 2.0-3.5 mm" ;; esac
done
[ "$(distinct "$T/om.xml")" -le 2 ] || fail "metric: more than 2 drills"
end

begin random_owned_drills
run random -n 30 --seed 4 --drills '#40,#35,#30,#25,2.5mm' -o "$T/r.xml"
expect_status 0
for dr in $(drills_of "$T/r.xml"); do
	case $dr in '#40' | '#35' | '#30' | '#25' | 2.5mm) ;; *) fail "random drew $dr" ;; esac
done
[ "$(distinct "$T/r.xml")" -eq 5 ] || fail "30 holes over 5 drills used $(distinct "$T/r.xml")"
run random -n 30 --seed 4 --drills '#40-#25' --max-drills 2 -o "$T/r2.xml"
expect_status 0
[ "$(distinct "$T/r2.xml")" -eq 2 ] || fail "--max-drills 2 used $(distinct "$T/r2.xml")"
run check "$T/r2.xml"
expect_status 0
# the same seed gives the same bytes
run random -n 30 --seed 4 --drills '#40-#25' --max-drills 2 -o "$T/r3.xml"
cmp -s "$T/r2.xml" "$T/r3.xml" || fail "the same seed gave another layout"
end

begin check_reports_drills
# a hole whose drill the design does not list
sed 's/drills="#40-#25"/drills="#40,#35,#30"/' "$ROOT/designs/default.xml" > "$T/off.xml"
run check "$T/off.xml"
expect_status 1
expect_out "hole 1 (#28) is outside the allowed #40,#35,#30: nearest allowed #30"
# one drill too many
sed 's/drills="#40-#25"/drills="#40-#25" max-drills="2"/' "$ROOT/designs/default.xml" > "$T/many.xml"
run check "$T/many.xml"
expect_status 1
expect_out "the holes use 11 distinct drills (#40,#37-#34,#32,#30-#27,#25)"
expect_out "more than the design's max-drills 2"
# a metric design reads, checks and writes back the same
sed -e 's/drills="#40-#25"/drills="2.5mm,#30,3.0mm-3.2mm"/' \
	-e 's/drill="#[0-9]*"/drill="3.1mm"/' "$ROOT/designs/default.xml" > "$T/metric.xml"
run check "$T/metric.xml"
expect_status 0
run convert "$T/metric.xml" -o "$T/metric2.xml"
expect_status 0
grep -q 'drills="#30,2.5mm,3.0mm-3.2mm"' "$T/metric2.xml" || fail "list written as $(grep -o 'drills="[^"]*"' "$T/metric2.xml")"
[ "$(grep -c 'drill="3.1mm"' "$T/metric2.xml")" -eq 20 ] || fail "metric holes not written back"
end

begin bad_drills_refused
for bad in '#99' '#0' '2.55mm' '16mm' '#40-2.5mm' '#40,,#30' 'seven' ''; do
	run random -n 5 --drills "$bad" -o "$T/bad.xml"
	expect_status 1
	expect_no_crash
	grep -q '^plenum: --drills' "$T/err" || fail "--drills '$bad': $(cat "$T/err")"
	expect_no_file "$T/bad.xml"
	run optimise --drills "$bad" --evals 5 --releases 1 --duration 1s --quiet -o "$T/bad.xml"
	expect_status 1
	expect_no_file "$T/bad.xml"
done
run random -n 5 --drills '2.55mm' -o "$T/bad.xml"
expect_err "0.1 mm steps; the nearest are 2.5mm and 2.6mm"
for cmd in random optimise; do
	run $cmd --max-drills 0 -o "$T/bad.xml"
	expect_status 1
	expect_err "plenum: --max-drills 0"
	expect_no_file "$T/bad.xml"
	run $cmd --max-drills two -o "$T/bad.xml"
	expect_status 2
	expect_no_file "$T/bad.xml"
done
# a list whose every drill is too wide for the array
printf '%s\n' '<?xml version="1.0" encoding="UTF-8"?>' \
	'<design xmlns="urn:plenum:design:1"><array shape="disc" radius="5mm" min-spacing="1mm"/><holes/></design>' \
	> "$T/tiny.xml"
run random -n 1 --base "$T/tiny.xml" --drills '12.0mm-15.5mm' -o "$T/bad.xml"
expect_status 1
expect_err "no drill of the list fits in the array"
expect_no_file "$T/bad.xml"
# hostile lists in a design file are refused by the reader
for v in '#40-#25-#20' '#40,' '1e9mm' '#40-#25,#40-#25,#40-#25,#40-#25,#40-#25,#40-#25,#40-#25,#40-#25,#40-#25,#40-#25,#40-#25,#40-#25,#40-#25,#40-#25,#40-#25,#40-#25,#40-#25,#40-#25'; do
	sed "s/drills=\"#40-#25\"/drills=\"$v\"/" "$ROOT/designs/default.xml" > "$T/h.xml"
	run check "$T/h.xml"
	expect_no_crash
	case $v in '#40-#25,#40-#25'*) expect_status 0 ;; *) expect_status 1 ;; esac
done
end
