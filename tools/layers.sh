#!/bin/sh
# tools/layers.sh BUILD: `make layers`.  The library's folders are layers
# along the data flow, and every arrow points down the list below: a file
# may include the private headers (src/LAYER/*.h) and the public headers
# (include/plenum/NAME.h, the API of src/LAYER/NAME.c, of the files
# src/LAYER/NAME_*.c or of the folder src/NAME/) only of its own layer and earlier ones, and its object file may
# call only functions defined there.  Prints each arrow that points up and
# exits 1 if there is one.  docs/architecture.md describes the layers.
set -eu
b=${1:-build}
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
LAYERS="util design sim score draw make track report study cli"

rank() {
	i=0
	for l in $LAYERS; do
		[ "$l" = "$1" ] && { echo $i; return; }
		i=$((i + 1))
	done
	echo "layers: src/$1/ is not a layer of tools/layers.sh" >&2
	echo 99
}

# home NAME: the layer a public header plenum/NAME.h belongs to: the API of
# src/LAYER/NAME.c, of a module split into src/LAYER/NAME_*.c, or of the
# folder src/NAME/.
home() {
	for l in $LAYERS; do
		if [ -f "src/$l/$1.c" ] || [ "$l" = "$1" ] || ls "src/$l/$1"_*.c > /dev/null 2>&1; then
			echo "$l"
			return
		fi
	done
	echo "?"
}

bad=$(mktemp "${TMPDIR:-/tmp}/plenum-layers.XXXXXX")
trap 'rm -f "$bad"' EXIT
for d in src/*/; do
	l=$(basename "$d")
	r=$(rank "$l")
	for f in "$d"*.c "$d"*.h; do
		[ -f "$f" ] || continue
		sed -n 's/^#include "\([^"]*\)".*/\1/p' "$f" | while read -r inc; do
			case $inc in
			plenum/*) hl=$(home "$(basename "$inc" .h)") ;;
			*/*) hl=${inc%%/*} ;;
			*) continue ;;
			esac
			if [ "$hl" = "?" ]; then
				echo "$f includes $inc, which belongs to no layer" >> "$bad"
			elif [ "$(rank "$hl")" -gt "$r" ]; then
				echo "$f ($l) includes $inc ($hl)" >> "$bad"
			fi
		done
	done
done
# Public headers: a header of a layer includes only its own layer's and
# earlier ones'.
for h in include/plenum/*.h; do
	n=$(basename "$h" .h)
	hl=$(home "$n")
	[ "$hl" = "?" ] && { echo "$h belongs to no layer (no src/*/$n.c or ${n}_*.c, no src/$n/)" >> "$bad"; continue; }
	sed -n 's/^#include "\([^"]*\)".*/\1/p' "$h" | while read -r inc; do
		il=$(home "$(basename "$inc" .h)")
		if [ "$il" != "?" ] && [ "$(rank "$il")" -gt "$(rank "$hl")" ]; then
			echo "$h ($hl) includes $inc ($il)" >> "$bad"
		fi
	done
done
# Calls: every plenum_ function an object uses is defined in its layer or
# an earlier one.
if [ -d "$b/obj" ]; then
	defs=$(mktemp "${TMPDIR:-/tmp}/plenum-defs.XXXXXX")
	trap 'rm -f "$bad" "$defs"' EXIT
	# objects: the library's, skipping any left by a source since removed.
	objects=$(for o in "$b"/obj/*/*.o; do
		s=${o#"$b"/obj/}
		case $s in gen/*) echo "$o" ;; *) [ -f "src/${s%.o}.c" ] && echo "$o" ;; esac
	done)
	for o in $objects; do
		l=$(basename "$(dirname "$o")")
		[ "$l" = gen ] && l=design
		nm --defined-only "$o" | awk -v l="$l" '$2 ~ /^[TDBRC]$/ && $3 ~ /^plenum_/ { print $3, l }'
	done | sort > "$defs"
	for o in $objects; do
		l=$(basename "$(dirname "$o")")
		[ "$l" = gen ] && continue
		r=$(rank "$l")
		nm --undefined-only "$o" | awk '$2 ~ /^plenum_/ { print $2 }' | sort -u | join - "$defs" |
			while read -r sym dl; do
				if [ "$(rank "$dl")" -gt "$r" ]; then
					echo "$(basename "$o" .o).c ($l) calls $sym ($dl)" >> "$bad"
				fi
			done
	done
fi
if [ -s "$bad" ]; then
	echo "layers: arrows that point up (the order is: $LAYERS):"
	sort -u "$bad"
	exit 1
fi
echo "layers: every include and call points down: $LAYERS"
