#!/bin/sh
# hash.sh [motion]: prints the SHA-256 that names the case files: the hash
# of `sha256sum` over each file (sorted by name) of tools/cfd/case/ for the
# steady sweep, or of tools/cfd/case/ and tools/cfd/motion/ together for
# the lean and fluctuation cases (which build on the steady case).  A
# result row carries the hash of the case files that computed it.
set -eu
cd "$(dirname "$0")"
if [ "${1:-}" = motion ]; then
	find case motion -type f ! -name '*.pyc' ! -path '*/__pycache__/*' ! -name cases.tsv |
		LC_ALL=C sort | xargs sha256sum | sha256sum | cut -c1-64
else
	cd case
	find . -type f ! -name '*.pyc' ! -path '*/__pycache__/*' | LC_ALL=C sort | xargs sha256sum | sha256sum | cut -c1-64
fi
