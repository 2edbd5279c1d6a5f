# tests/valgrind.d/gcode.sh: sourced by tests/valgrind.sh for each design $d
# (named $n): `plenum gcode` in a cycle dialect and an expanded one, split
# with a tool table and a spot pass, and one program parked at G30.
vgrun "gcode-linuxcnc/$n" gcode "$d" -o "$tmp/g.ngc" --tool-table "$tmp/tool.tbl" --spot 0.5mm
vgrun "gcode-grbl-peck-inch/$n" gcode "$d" --dialect grbl --peck 1mm --units in --origin corner -o "$tmp/g.ngc"
vgrun "gcode-one-program/$n" gcode "$d" --tool-length same --park g30 --rpm 12000 -o "$tmp/g.ngc"
