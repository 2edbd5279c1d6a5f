# tests/valgrind.d/export.sh: sourced by tests/valgrind.sh for each design $d
# (named $n): `plenum export` in every format, the holes-only SVG read back,
# and a drill-budgeted random layout.
vgrun "export-dxf/$n" export "$d" -o "$tmp/e.dxf"
vgrun "export-excellon-inch/$n" export "$d" --units in --origin corner -o "$tmp/e.drl"
vgrun "export-svg/$n" export "$d" -o "$tmp/e.svg"
vgrun "export-svg-read/$n" convert "$tmp/e.svg" -o "$tmp/e.xml"
vgrun "export-csv/$n" export "$d" -o "$tmp/e.csv"
vgrun "random-drills/$n" random --base "$d" -n 5 --drills '#40,#30,2.5mm-3.0mm' --max-drills 2 -o "$tmp/rd.xml"
