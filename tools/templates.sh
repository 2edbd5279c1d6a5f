#!/bin/sh
# tools/templates.sh [PLENUM [DESIGNS [OUT]]]: renders, for every design in
# DESIGNS (designs/), what a workshop needs into OUT (templates/), as
# `make templates` does.
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
plenum=${1:-$root/build/plenum}
designs=${2:-$root/designs}
out=${3:-$root/templates}
mkdir -p "$out"

# --- drilling templates: templates/NAME.pdf (letter, tiled where the sheet
# does not fit) and templates/NAME.svg (one page, the design inside).
for d in "$designs"/*.xml; do
	[ -f "$d" ] || continue
	name=$(basename "$d" .xml)
	"$plenum" template "$d" -o "$out/$name.pdf"
	"$plenum" template "$d" -o "$out/$name.svg"
done

# --- G-code: templates/NAME-K-TN.ngc, the LinuxCNC programs (mm, origin at
# the sheet centre, one per drill) and templates/NAME.tbl, their tool table,
# for each design; `plenum gcode --help` for other dialects.
for d in "$designs"/*.xml; do
	[ -f "$d" ] || continue
	name=$(basename "$d" .xml)
	rm -f "$out/$name.ngc" "$out/$name"-[0-9]*-T*.ngc
	"$plenum" gcode "$d" -o "$out/$name.ngc" --tool-table "$out/$name.tbl"
done
