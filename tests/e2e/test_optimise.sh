#!/bin/sh
# tests/e2e/test_optimise.sh: `plenum optimise` end to end on tiny budgets
# (3 releases of 10 s): a valid design with its provenance, the same bytes
# for the same seed on 1 and 2 threads, the 30 s checkpoint and a clean
# stop on SIGINT and SIGTERM, every algorithm, --log, --resume, --time, and
# the impossible request refused at once.
. "$(dirname "$0")/lib.sh"
tiny="--releases 3 --duration 10s --quiet"

# attr FILE NAME: an attribute of FILE's provenance element.
attr() { sed -n "s/.*<provenance.* $2=\"\([^\"]*\)\".*/\1/p" "$1"; }

begin optimise_short_run_valid
run optimise "$ROOT/designs/default-regulated.xml" --evals 10 $tiny --threads 1 -o "$T/a.xml"
expect_status 0
expect_out "J in-sample"
expect_out "held-out"
expect_file "$T/a.xml"
cp "$T/out" "$T/a.out"
run check "$T/a.xml"
expect_status 0
expect_out "valid: 20 holes"
[ "$(attr "$T/a.xml" evaluations)" = 10 ] || fail "provenance evaluations '$(attr "$T/a.xml" evaluations)', expected 10"
[ "$(attr "$T/a.xml" releases)" = 3 ] || fail "provenance releases '$(attr "$T/a.xml" releases)'"
[ "$(attr "$T/a.xml" duration)" = 10s ] || fail "provenance duration '$(attr "$T/a.xml" duration)'"
[ "$(attr "$T/a.xml" seed)" = 1 ] || fail "provenance seed '$(attr "$T/a.xml" seed)'"
[ -n "$(attr "$T/a.xml" j-in-sample)" ] || fail "no in-sample J in the provenance"
[ -n "$(attr "$T/a.xml" j-held-out)" ] || fail "no held-out J in the provenance"
# The printed J values are the stored ones, and evaluate agrees.
js=$(attr "$T/a.xml" j-in-sample)
jh=$(attr "$T/a.xml" j-held-out)
near "$(sed -n 's/.*J in-sample \([0-9.]*\).*/\1/p' "$T/a.out")" "$js" 1e-6 || fail "printed in-sample J differs from $js"
near "$(sed -n 's/.*held-out \([0-9.]*\).*/\1/p' "$T/a.out")" "$jh" 1e-6 || fail "printed held-out J differs from $jh"
run evaluate "$T/a.xml" --releases 3 --duration 10s --stream 1 --json
expect_status 0
jev=$(sed -n 's/.*"objective": *\([0-9.eE+-]*\).*/\1/p' "$T/out")
near "$jev" "$jh" 1e-12 || fail "evaluate --stream 1 gives J $jev, the provenance $jh"
end

begin optimise_same_seed_same_bytes
run optimise "$ROOT/designs/default.xml" --algorithm esch --evals 12 --seed 5 $tiny --threads 1 -o "$T/s1.xml"
expect_status 0
run optimise "$ROOT/designs/default.xml" --algorithm esch --evals 12 --seed 5 $tiny --threads 2 -o "$T/s2.xml"
expect_status 0
cmp -s "$T/s1.xml" "$T/s2.xml" || fail "seed 5 on 1 and 2 threads gave different files"
run optimise "$ROOT/designs/default.xml" --algorithm esch --evals 12 --seed 6 $tiny --threads 2 -o "$T/s3.xml"
! cmp -s "$T/s1.xml" "$T/s3.xml" || fail "seeds 5 and 6 gave the same file"
end

begin optimise_checkpoint_and_sigint
set +e
"$PLENUM" optimise "$ROOT/designs/default-regulated.xml" --evals 1000000 $tiny --threads 1 \
	--log "$T/int.tsv" -o "$T/int.xml" > "$T/out" 2> "$T/err" &
pid=$!
# The best design so far reaches OUT within 30 s, while the search runs.
t0=$(date +%s)
while [ ! -e "$T/int.xml" ] && [ $(($(date +%s) - t0)) -lt 45 ] && kill -0 $pid 2> /dev/null; do
	sleep 0.5
done
waited=$(($(date +%s) - t0))
kill -0 $pid 2> /dev/null || fail "the search ended by itself: $(cat "$T/err")"
[ -e "$T/int.xml" ] || fail "no checkpoint at OUT after $waited s"
[ "$waited" -le 32 ] || fail "the first checkpoint took $waited s"
cp "$T/int.xml" "$T/ckpt.xml" 2> /dev/null
kill -INT $pid
wait $pid
status=$?
expect_status 0
expect_out "stopped by SIGINT"
run check "$T/ckpt.xml"
expect_status 0
ck=$(attr "$T/ckpt.xml" evaluations)
[ -n "$ck" ] && [ "$ck" -ge 1 ] || fail "checkpoint provenance evaluations '$ck'"
[ -z "$(attr "$T/ckpt.xml" j-held-out)" ] || fail "a checkpoint claims a held-out J"
ev=$(attr "$T/int.xml" evaluations)
[ -n "$ev" ] && [ "$ev" -ge "$ck" ] && [ "$ev" -lt 1000000 ] || fail "evaluations '$ev' after SIGINT (checkpoint $ck)"
[ -n "$(attr "$T/int.xml" j-held-out)" ] || fail "no held-out J after SIGINT"
lines=$(($(wc -l < "$T/int.tsv") - 1))
[ "$lines" -eq "$ev" ] || fail "log has $lines evaluations, the design $ev"
run check "$T/int.xml"
expect_status 0
ls -a "$T" | grep -q '^\.int\.' && fail "temporary files left: $(ls -a "$T")"
end

begin optimise_sigint_at_once
set +e
"$PLENUM" optimise "$ROOT/designs/default-regulated.xml" --evals 1000000 $tiny -o "$T/now.xml" > "$T/out" 2> "$T/err" &
pid=$!
sleep 1
kill -TERM $pid
wait $pid
status=$?
expect_status 0
expect_out "stopped by SIGTERM"
run check "$T/now.xml"
expect_status 0
end

begin optimise_every_algorithm
run optimise --help
expect_status 0
for a in isres crs2-lm esch mlsl-lds sbplx cobyla bobyqa random; do
	grep -q "^      $a " "$T/out" || fail "--help does not list $a"
done
for a in isres crs2-lm esch mlsl-lds sbplx cobyla bobyqa random; do
	run optimise "$ROOT/designs/default-regulated.xml" --algorithm $a --evals 6 --releases 2 --duration 10s --quiet -o "$T/alg-$a.xml"
	expect_status 0
	[ "$(attr "$T/alg-$a.xml" algorithm)" = "$a" ] || fail "$a: provenance algorithm '$(attr "$T/alg-$a.xml" algorithm)'"
	[ "$(attr "$T/alg-$a.xml" evaluations)" = 6 ] || fail "$a: $(attr "$T/alg-$a.xml" evaluations) evaluations"
	run check "$T/alg-$a.xml"
	expect_status 0
done
run optimise "$ROOT/designs/default-regulated.xml" --algorithm simplex -o "$T/no.xml"
expect_status 2
expect_err "unknown algorithm"
expect_no_file "$T/no.xml"
end

begin optimise_log
run optimise "$ROOT/designs/small.xml" --evals 7 $tiny --log "$T/l.tsv" -o "$T/l.xml"
expect_status 0
[ "$(head -n 1 "$T/l.tsv")" = "$(printf 'eval\tJ\tbest\tseconds')" ] || fail "log header: $(head -n 1 "$T/l.tsv")"
awk -F '\t' 'NR > 1 { if (NF != 4 || $1 != NR - 1 || $3 + 0 < $2 + 0 || $3 + 0 < best || $4 + 0 < 0) bad = 1; best = $3 + 0 }
	END { exit bad || NR != 8 }' "$T/l.tsv" || fail "log rows: $(cat "$T/l.tsv")"
best=$(tail -n 1 "$T/l.tsv" | cut -f3)
near "$best" "$(attr "$T/l.xml" j-in-sample)" 1e-12 || fail "log's best $best is not the design's J"
end

begin optimise_resume
run optimise "$ROOT/designs/default-regulated.xml" --algorithm crs2-lm --evals 8 --seed 3 $tiny -o "$T/r1.xml"
expect_status 0
run optimise --resume "$T/r1.xml" --evals 13 --quiet --log "$T/r2.tsv" -o "$T/r2.xml"
expect_status 0
[ "$(attr "$T/r2.xml" evaluations)" = 13 ] || fail "resumed evaluations '$(attr "$T/r2.xml" evaluations)', expected 13"
[ "$(attr "$T/r2.xml" algorithm)" = crs2-lm ] || fail "resume did not keep the algorithm"
[ "$(attr "$T/r2.xml" seed)" = 3 ] || fail "resume did not keep the seed"
[ "$(attr "$T/r2.xml" releases)" = 3 ] || fail "resume did not keep the releases"
[ "$(sed -n 2p "$T/r2.tsv" | cut -f1)" = 9 ] || fail "the resumed log starts at $(sed -n 2p "$T/r2.tsv" | cut -f1), not 9"
# The resumed start is scored first on the same release set.
near "$(sed -n 2p "$T/r2.tsv" | cut -f2)" "$(attr "$T/r1.xml" j-in-sample)" 1e-12 || fail "the resumed start scores differently"
awk -v a="$(attr "$T/r1.xml" j-in-sample)" -v b="$(attr "$T/r2.xml" j-in-sample)" 'BEGIN { exit !(b >= a) }' ||
	fail "resuming lost ground"
run check "$T/r2.xml"
expect_status 0
run optimise --resume "$T/r2.xml" --evals 13 --quiet -o "$T/r3.xml"
expect_status 1
expect_err "spent already"
expect_no_file "$T/r3.xml"
run optimise "$ROOT/designs/default-regulated.xml" --resume "$T/r2.xml" -o "$T/r3.xml"
expect_status 2
end

begin optimise_time_limit
t0=$(date +%s)
run optimise "$ROOT/designs/default-regulated.xml" --evals 1000000 --time 1s $tiny -o "$T/t.xml"
t1=$(date +%s)
expect_status 0
expect_out "time limit reached"
[ $((t1 - t0)) -lt 20 ] || fail "--time 1s took $((t1 - t0)) s"
run check "$T/t.xml"
expect_status 0
end

begin optimise_impossible_fails_fast
sed 's/min-spacing="0.4in"/min-spacing="1in"/' "$ROOT/designs/default-regulated.xml" > "$T/wide.xml"
t0=$(date +%s%N)
run optimise "$T/wide.xml" -n 60 -o "$T/imp.xml"
t1=$(date +%s%N)
expect_status 1
expect_err "60 holes cannot keep 1 in"
expect_err "at most 27 fit"
expect_no_file "$T/imp.xml"
ms=$(((t1 - t0) / 1000000))
[ "$ms" -lt 1000 ] || fail "the impossible request took $ms ms"
end

begin optimise_usage
run optimise "$ROOT/designs/default-regulated.xml"
expect_status 2
expect_err "no output"
run optimise "$ROOT/designs/default-regulated.xml" --evals 0 -o "$T/u.xml"
expect_status 2
run optimise "$ROOT/designs/default-regulated.xml" --duration 10 -o "$T/u.xml"
expect_status 2
run optimise "$ROOT/designs/default-regulated.xml" -o "$T/u.tsv"
expect_status 2
run optimise "$T/missing.xml" -o "$T/u.xml"
expect_status 1
expect_no_file "$T/u.xml"
t0=$(date +%s)
run optimise "$ROOT/designs/default-regulated.xml" -o "$T/nodir/u.xml"
expect_status 1
expect_err "cannot write"
[ $(($(date +%s) - t0)) -lt 5 ] || fail "an unwritable OUT was found only after the search"
run optimise "$ROOT/designs/default-regulated.xml" --releases 3 --duration 1s -o "$T/u.xml"
expect_status 1
expect_no_file "$T/u.xml"
end

# The built device (designs/default.xml: 3 cfm behind a valve): a short
# search's layout beats the design's own by at least 0.05 in J, both scored
# over their valve curves on 64 releases the search never saw (stream 2).
begin optimise_beats_the_built_device
run optimise "$ROOT/designs/default.xml" --evals 100 --releases 32 --duration 30s --seed 1 --quiet -o "$T/built.xml"
expect_status 0
run evaluate --stream 2 --releases 64 --json "$ROOT/designs/default.xml" "$T/built.xml"
expect_status 0
j0=$(sed -n '1s/.*"objective":\([0-9.eE+-]*\).*/\1/p' "$T/out")
j1=$(sed -n '2s/.*"objective":\([0-9.eE+-]*\).*/\1/p' "$T/out")
echo "#   held-out J: designs/default.xml $j0, optimised $j1"
awk -v a="$j0" -v b="$j1" 'BEGIN { exit !(b >= a + 0.05) }' || fail "optimised J $j1 is not 0.05 above the design's $j0"
end
