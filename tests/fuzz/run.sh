#!/bin/sh
# tests/fuzz/run.sh: builds every libFuzzer harness tests/fuzz/fuzz_*.c with
# clang against the library sources and runs each for a bounded time
# (FUZZ_SECONDS, default 60).
set -eu
root=$(cd "$(dirname "$0")/../.." && pwd)
cd "$root"
secs=${FUZZ_SECONDS:-60}
out=build/fuzz
mkdir -p "$out"
flags="-std=c11 -D_POSIX_C_SOURCE=200809L -D_DEFAULT_SOURCE -g -O1 -ffp-contract=off -pthread \
	-fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -Iinclude -Isrc $(pkg-config --cflags nlopt cairo libxml-2.0 fftw3 libpng)"
libs="$(pkg-config --libs nlopt cairo libxml-2.0 fftw3 libpng) -lm"
make --no-print-directory build/gen/schema_xsd.c build/gen/study_xsd.c >/dev/null
# The MPI transport is built only by `make MPI=1`.
lib=$(ls src/*/*.c | grep -v '^src/cli/' | grep -v '^src/study/study_mpi\.c$')
for h in tests/fuzz/fuzz_*.c; do
	name=$(basename "$h" .c)
	echo "== $name ($secs s)"
	# shellcheck disable=SC2086
	clang $flags -o "$out/$name" "$h" $lib build/gen/schema_xsd.c build/gen/study_xsd.c $libs
	mkdir -p "$out/$name.corpus"
	seeds="tests/fuzz/corpus/${name#fuzz_}"
	if [ -d "$seeds" ]; then
		"$out/$name" -max_total_time="$secs" -timeout=5 -rss_limit_mb=2048 "$out/$name.corpus" "$seeds"
	else
		"$out/$name" -max_total_time="$secs" -timeout=5 -rss_limit_mb=2048 "$out/$name.corpus"
	fi
done
