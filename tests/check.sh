#!/bin/sh
# tests/check.sh [--quick]: runs every unit and end-to-end test on build/,
# then (unless --quick) the same suite on the ASan/UBSan build in
# build/asan/, then valgrind over the CLI on every design in designs/.
# Prints one line per test and ends with "N passed, N failed".
set -u
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
quick=0
[ "${1:-}" = "--quick" ] && quick=1
log=$(mktemp "${TMPDIR:-/tmp}/plenum-check.XXXXXX")
trap 'rm -f "$log"' EXIT

# suite PHASE BUILD: the unit binaries and e2e scripts against BUILD.
suite() {
	phase=$1
	b=$2
	for t in "$b"/tests/test_*; do
		[ -x "$t" ] || continue
		name=$(basename "$t")
		out=$(cd "$root" && timeout 900 "$t" 2>&1)
		rc=$?
		printf '%s\n' "$out" | sed -n -E "s%^(PASS|FAIL) %\1 $phase/$name/%p; /^#/p" | tee -a "$log"
		if [ $rc -ne 0 ] && ! printf '%s\n' "$out" | grep -q '^FAIL '; then
			echo "FAIL $phase/$name (exit status $rc)" | tee -a "$log"
			printf '%s\n' "$out" | tail -n 20
		fi
	done
	for s in tests/e2e/test_*.sh; do
		[ -f "$s" ] || continue
		name=$(basename "$s" .sh)
		out=$(PLENUM="$root/$b/plenum" BUILD="$root/$b" ROOT="$root" timeout 1800 sh "$s" 2>&1)
		rc=$?
		printf '%s\n' "$out" | sed -n -E "s%^(PASS|FAIL) %\1 $phase/$name/%p; /^#/p" | tee -a "$log"
		if [ $rc -ne 0 ] && ! printf '%s\n' "$out" | grep -q '^FAIL '; then
			echo "FAIL $phase/$name (exit status $rc)" | tee -a "$log"
			printf '%s\n' "$out" | tail -n 20
		fi
	done
}

# static checks: no compiler warnings under gcc (clang's are errors in the
# sanitizer build) and every exported symbol carries the plenum_ prefix.
static_checks() {
	if out=$(make --no-print-directory BUILD=build/werror CC=gcc CFLAGS='-O2 -Werror' \
		build/werror/libplenum.a build/werror/plenum 2>&1); then
		echo "PASS static/gcc-no-warnings"
	else
		echo "FAIL static/gcc-no-warnings"
		printf '%s\n' "$out" | grep -E 'warning|error' | head -n 20 | sed 's/^/#   /'
	fi
	if out=$(make --no-print-directory symbols 2>&1); then
		echo "PASS static/symbols-prefixed"
	else
		echo "FAIL static/symbols-prefixed"
		printf '%s\n' "$out" | head -n 20 | sed 's/^/#   /'
	fi
	if out=$(make --no-print-directory layers 2>&1); then
		echo "PASS static/layers-point-down"
	else
		echo "FAIL static/layers-point-down"
		printf '%s\n' "$out" | head -n 20 | sed 's/^/#   /'
	fi
}

export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
static_checks | tee -a "$log"
suite plain build
if [ $quick -eq 0 ]; then
	ASAN_OPTIONS=detect_leaks=1:abort_on_error=0 suite asan build/asan
	sh tests/valgrind.sh build/plenum | tee -a "$log"
fi

passed=$(grep -c '^PASS ' "$log")
failed=$(grep -c '^FAIL ' "$log")
echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ] && [ "$passed" -gt 0 ]
