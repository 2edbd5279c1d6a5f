#!/bin/sh
# hash.sh [FAMILY]: prints the SHA-256 that names the case files: the hash
# of `sha256sum` over each file (sorted by name) of tools/cfd/case/ for the
# steady sweep, or of tools/cfd/case/ and tools/cfd/FAMILY/ together for a
# family of cases built on the steady case (motion: the lean and the
# fluctuation; nozzle: the top-hat jet of the near-field check).  Each
# family's cases.tsv is left out: it lists the cases, each result names its
# own.  A result row carries the hash of the case files that computed it.
set -eu
cd "$(dirname "$0")"
if [ -n "${1:-}" ]; then
	case $1 in
	motion | nozzle) ;;
	*) echo "hash.sh: no family of cases '$1' (motion or nozzle)" >&2; exit 1 ;;
	esac
	find case "$1" -type f ! -name '*.pyc' ! -path '*/__pycache__/*' ! -name cases.tsv |
		LC_ALL=C sort | xargs sha256sum | sha256sum | cut -c1-64
else
	cd case
	find . -type f ! -name '*.pyc' ! -path '*/__pycache__/*' | LC_ALL=C sort | xargs sha256sum | sha256sum | cut -c1-64
fi
