#!/bin/sh
# tools/run.sh PLENUM: the main job of `make run` on the bundled default
# design: optimise designs/default.xml and write what a workshop needs for
# the result into templates/ (the design, its 1:1 drilling template as PDF
# and SVG, its LinuxCNC drilling program).
set -eu
plenum=$1
mkdir -p templates build
echo "== a random layout (seed 1), checked and converted"
"$plenum" random --seed 1 -o build/random.xml
"$plenum" check build/random.xml
"$plenum" convert build/random.xml -o build/random.tsv
echo "== designs/default.xml"
"$plenum" check designs/default.xml

# The search: 600 evaluations of 64 releases x 30 s over the valve curve on
# every core, about 45 s on two idle cores; --time keeps `make run` within
# its two minutes on a busy machine, writing the best design found by then.
echo "== optimise designs/default.xml -> templates/default-optimised.xml"
"$plenum" optimise designs/default.xml --evals 600 --releases 64 --duration 30s --seed 1 \
	--time 80s --log build/default-optimised.tsv -o templates/default-optimised.xml
"$plenum" check templates/default-optimised.xml
echo "== the start and the result on 128 releases the search never saw (stream 2)"
"$plenum" evaluate --stream 2 designs/default.xml templates/default-optimised.xml
echo "== the workshop's files"
"$plenum" template templates/default-optimised.xml -o templates/default-optimised.pdf
"$plenum" template templates/default-optimised.xml -o templates/default-optimised.svg
"$plenum" gcode templates/default-optimised.xml -o templates/default-optimised.ngc
echo "== templates/"
ls -l templates/default-optimised*
