#!/bin/sh
# tests/e2e/test_study.sh: `plenum study` end to end on small studies (a few
# releases, budgets of tens of evaluations): the files of every cell and
# the summary, the same bytes for any thread count, for a cell computed
# alone and for a rerun; a study killed by SIGKILL or stopped by SIGINT and
# rerun gives the bytes of an uninterrupted one; hostile and bad specs are
# refused; and the MPI build (make MPI=1) under mpirun -n 1, 2 and 3, and
# after one of its ranks is killed, writes the bytes of the threaded run.
. "$(dirname "$0")/lib.sh"

# spec FILE NAME AXES CELL EVAL: a study spec on designs/default.xml.
spec() {
	cat > "$1" <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<study xmlns="urn:plenum:study:1" name="$2" seed="3">
  <base design="$ROOT/designs/default.xml"/>
  <axes>$3</axes>
  <cell $4/>
  <evaluation $5/>
</study>
EOF
}
spec "$T/small.xml" small '<holes values="6 10"/><drills values="#40 #30"/>' \
	'random="4" seeds="2" evaluations="6"' 'releases="4" duration="10s"'
# Eight cells of about a third of a second each: long enough to be killed
# after the first is written and before the last.
spec "$T/kill.xml" kill '<holes values="8 12"/><min-spacing values="0.4in 0.5in"/><drills values="#40 #28"/>' \
	'random="3" seeds="1" evaluations="30"' 'releases="16" duration="30s"'

# same_tree A B: the two folders hold the same files (hidden ones too) with
# the same bytes.
same_tree() {
	la=$(cd "$1" && find . | LC_ALL=C sort)
	lb=$(cd "$2" && find . | LC_ALL=C sort)
	[ "$la" = "$lb" ] || { fail "$1 and $2 hold different files: $(printf '%s\n' "$la" "$lb" | sort | uniq -u | head -5 | tr '\n' ' ')"; return; }
	for f in $(cd "$1" && find . -type f); do
		cmp -s "$1/$f" "$2/$f" || fail "$f differs between $1 and $2"
	done
}

begin study_small_files
run study "$T/small.xml" -o "$T/a" --threads 1
expect_status 0
expect_out "4 cells (0 kept"
expect_out "wrote $T/a/summary.tsv"
expect_err "plenum: study: cells 4/4"
[ "$(ls "$T/a/cells"/*.tsv | wc -l)" -eq 4 ] || fail "$(ls "$T/a/cells"/*.tsv | wc -l) cell tables, expected 4"
[ "$(ls "$T/a/cells"/*.xml | wc -l)" -eq 4 ] || fail "$(ls "$T/a/cells"/*.xml | wc -l) best designs, expected 4"
[ "$(wc -l < "$T/a/summary.tsv")" -eq 5 ] || fail "summary has $(wc -l < "$T/a/summary.tsv") lines, expected a header and 4 cells"
# Each cell's table: 4 random layouts and 2 optimisations, all placed.
t="$T/a/cells/holes-10_drills-30.tsv"
[ "$(grep -c '^random	' "$t")" -eq 4 ] || fail "$t: $(grep -c '^random	' "$t") random rows"
[ "$(grep -c '^optimised	' "$t")" -eq 2 ] || fail "$t: $(grep -c '^optimised	' "$t") optimised rows"
[ "$(awk -F'\t' '$1 != "kind" && $4 == "ok"' "$t" | wc -l)" -eq 6 ] || fail "$t: not every layout placed"
# An optimisation spends its budget and two re-scores.
[ "$(awk -F'\t' '$1 == "optimised" {print $12}' "$t" | sort -u)" = 8 ] || fail "optimisations' evaluations: $(awk -F'\t' '$1 == "optimised" {print $12}' "$t" | tr '\n' ' ')"
# The summary's quantiles agree with the cell's rows: its random median is
# the mean of the middle two of four J values.
med=$(awk -F'\t' '$1 == "random" {print $5}' "$t" | sort -g | sed -n '2p;3p' | awk '{s += $1} END {printf "%.6f", s / 2}')
got=$(awk -F'\t' '$1 == "holes-10_drills-30" {print $7}' "$T/a/summary.tsv")
[ "$med" = "$got" ] || fail "summary's random median $got, the rows give $med"
best=$(awk -F'\t' '$1 == "holes-10_drills-30" {print $17}' "$T/a/summary.tsv")
max=$(awk -F'\t' '$1 != "kind" && $1 !~ /^#/ {print $5}' "$t" | sort -g | tail -1 | awk '{printf "%.6f", $1}')
[ "$best" = "$max" ] || fail "summary's best J $best, the rows' highest $max"
# The best design is valid, has the cell's holes and drills, and scores the
# best J on the reported release set.
run check "$T/a/cells/holes-10_drills-30.xml"
expect_status 0
expect_out "10 holes"
[ "$(grep -c 'drill="#30"' "$T/a/cells/holes-10_drills-30.xml")" -eq 10 ] || fail "the #30 cell's best design is not drilled #30 throughout"
run evaluate "$T/a/cells/holes-10_drills-30.xml" --releases 4 --duration 10s --stream 1 --json
jev=$(sed -n 's/.*"objective": *\([0-9.eE+-]*\).*/\1/p' "$T/out")
near "$jev" "$best" 5e-7 || fail "evaluate gives the best design J $jev, the summary $best"
n=$(pdfinfo "$T/a/study.pdf" 2>/dev/null | sed -n 's/^Pages: *//p')
[ "$n" = 4 ] || fail "study.pdf has '$n' pages, expected 4 (overview, two axes, heat map)"
end

begin study_same_bytes_threads_rerun_one_cell
run study "$T/small.xml" -o "$T/b" --threads 2 --quiet
expect_status 0
same_tree "$T/a" "$T/b"
# A rerun keeps every cell (no evaluation) and rewrites the same bytes.
cp -R "$T/a" "$T/a0"
run study "$T/small.xml" -o "$T/a" --quiet
expect_status 0
expect_out "4 cells (4 kept from an earlier run), 0 evaluations"
same_tree "$T/a0" "$T/a"
# One cell alone, in a folder of its own, has the same bytes.
run study "$T/small.xml" -o "$T/one" --cell holes-6_drills-30 --quiet
expect_status 0
[ "$(ls "$T/one/cells" | wc -l)" -eq 2 ] || fail "--cell wrote $(ls "$T/one/cells" | wc -l) files, expected 2"
cmp -s "$T/one/cells/holes-6_drills-30.tsv" "$T/a/cells/holes-6_drills-30.tsv" || fail "the cell computed alone differs"
cmp -s "$T/one/cells/holes-6_drills-30.xml" "$T/a/cells/holes-6_drills-30.xml" || fail "the cell's design computed alone differs"
expect_no_file "$T/one/summary.tsv"
run study "$T/small.xml" -o "$T/one" --cell holes-7 --quiet
expect_status 1
expect_err "no cell named 'holes-7'"
end

begin study_other_spec_refused
spec "$T/other.xml" small '<holes values="6 10"/><drills values="#40 #30"/>' \
	'random="4" seeds="2" evaluations="7"' 'releases="4" duration="10s"'
cp -R "$T/a" "$T/a1"
run study "$T/other.xml" -o "$T/a1" --quiet
expect_status 1
expect_err "was computed for other parameters"
same_tree "$T/a0" "$T/a1"
end

# interrupted SIGNAL: the kill study, stopped by SIGNAL after its first
# cell is written, then rerun; the result must equal the uninterrupted run.
interrupted() {
	sig=$1
	rm -rf "$T/k"
	"$PLENUM" study "$T/kill.xml" -o "$T/k" --threads 1 > "$T/k.out" 2> "$T/k.err" &
	pid=$!
	t0=$(date +%s)
	while [ "$(ls "$T/k/cells" 2>/dev/null | grep -c '^[^.].*\.tsv$')" -lt 1 ] && kill -0 $pid 2> /dev/null &&
		[ $(($(date +%s) - t0)) -lt 300 ]; do
		sleep 0.02
	done
	kill -$sig $pid 2> /dev/null
	wait $pid
	st=$?
	done_cells=$(ls "$T/k/cells" | grep -c '^[^.].*\.tsv$')
	[ "$done_cells" -ge 1 ] && [ "$done_cells" -lt 8 ] || fail "$done_cells of 8 cells finished when $sig arrived: not mid-way"
	[ ! -e "$T/k/summary.tsv" ] || fail "an interrupted study wrote its summary"
	if [ "$sig" = INT ]; then
		[ $st -eq 1 ] || fail "SIGINT: exit status $st, expected 1"
		grep -qF "study stopped by SIGINT" "$T/k.err" || fail "SIGINT: stderr lacks the stop message: $(head -c 300 "$T/k.err")"
		! ls -a "$T/k/cells" | grep -q '^\.[^.]' || fail "SIGINT left temporary files: $(ls -a "$T/k/cells" | grep '^\.[^.]')"
	else
		[ $st -eq 137 ] || fail "SIGKILL: exit status $st, expected 137"
	fi
	run study "$T/kill.xml" -o "$T/k" --threads 1 --quiet
	expect_status 0
	expect_out "($done_cells kept from an earlier run)"
	same_tree "$T/k0" "$T/k"
}

begin study_sigkill_then_rerun
run study "$T/kill.xml" -o "$T/k0" --threads 1 --quiet
expect_status 0
interrupted KILL
end

begin study_sigint_then_rerun
interrupted INT
end

begin study_bad_specs_refused
for f in "$ROOT"/tests/data/study-*.xml; do
	run study "$f" -o "$T/bad"
	expect_status 1
	expect_no_crash
	grep -q '^plenum: ' "$T/err" || fail "$(basename "$f"): no 'plenum: ' message: $(head -c 200 "$T/err")"
	! grep -q 'TOP SECRET\|lollol' "$T/err" || fail "$(basename "$f"): an entity was expanded"
	expect_no_file "$T/bad"
done
run study "$ROOT/tests/data/study-xxe.xml" -o "$T/bad"
expect_err "document type declarations are refused"
run study "$ROOT/tests/data/study-missing-unit.xml" -o "$T/bad"
expect_err "'10' has no unit"
run study "$ROOT/tests/data/study-duplicate-value.xml" -o "$T/bad"
expect_err "'25.4mm' repeats '1in'"
run study "$ROOT/tests/data/study-too-many-cells.xml" -o "$T/bad"
expect_err "more than 100000 cells"
run study "$ROOT/tests/data/study-short-releases.xml" -o "$T/bad"
expect_err "element 'evaluation': duration 3 s"
run study "$T/small.xml"
expect_status 2
expect_err "give -o DIR"
run study -o "$T/bad"
expect_status 2
expect_err "no SPEC"
end

# ---- the MPI build ----

mpi_ok=1
begin study_mpi_build
if ! out=$(cd "$ROOT" && make --no-print-directory -j2 MPI=1 build/mpi/plenum 2>&1); then
	fail "make MPI=1 failed: $(printf '%s\n' "$out" | tail -n 5)"
	mpi_ok=0
fi
MPIPLENUM="$ROOT/build/mpi/plenum"
nm "$MPIPLENUM" 2>/dev/null | grep -q ' MPI_Init_thread' || { fail "build/mpi/plenum does not call MPI"; mpi_ok=0; }
end

if [ "$(id -u)" = 0 ]; then
	export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fi
mpi() {
	set +e
	mpirun --oversubscribe -n "$@" > "$T/out" 2> "$T/err" < /dev/null
	status=$?
}

if [ $mpi_ok -eq 1 ]; then
	begin study_mpi_1_2_3_ranks_same_bytes
	for n in 1 2 3; do
		mpi $n "$MPIPLENUM" study "$T/small.xml" -o "$T/m$n" --quiet
		expect_status 0
		expect_out "on $n rank"
		same_tree "$T/a0" "$T/m$n"
	done
	end

	begin study_mpi_dead_rank_then_rerun
	rm -rf "$T/kd"
	mpirun --oversubscribe -n 2 "$MPIPLENUM" study "$T/kill.xml" -o "$T/kd" > "$T/kd.out" 2> "$T/kd.err" < /dev/null &
	mp=$!
	t0=$(date +%s)
	while [ "$(ls "$T/kd/cells" 2>/dev/null | grep -c '^[^.].*\.tsv$')" -lt 1 ] && kill -0 $mp 2> /dev/null &&
		[ $(($(date +%s) - t0)) -lt 300 ]; do
		sleep 0.02
	done
	# Rank 1 is the child of mpirun whose environment says so.
	victim=""
	for p in $(ps -o pid= --ppid $mp); do
		if tr '\0' '\n' < /proc/$p/environ 2> /dev/null | grep -qx OMPI_COMM_WORLD_RANK=1; then
			victim=$p
		fi
	done
	[ -n "$victim" ] || fail "no rank 1 among mpirun's children"
	[ -n "$victim" ] && kill -KILL "$victim"
	wait $mp
	st=$?
	[ $st -ne 0 ] || fail "mpirun exited 0 after a rank was killed"
	grep -qE "study stopped|rank 1|exited on signal 9" "$T/kd.err" || fail "no message about the dead rank: $(head -c 300 "$T/kd.err")"
	done_cells=$(ls "$T/kd/cells" | grep -c '^[^.].*\.tsv$')
	[ "$done_cells" -lt 8 ] || fail "all 8 cells finished before the rank was killed"
	mpi 2 "$MPIPLENUM" study "$T/kill.xml" -o "$T/kd" --quiet
	expect_status 0
	expect_out "($done_cells kept from an earlier run)"
	same_tree "$T/k0" "$T/kd"
	end
fi
