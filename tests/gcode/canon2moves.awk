# tests/gcode/canon2moves.awk: turns the canonical machining calls that
# LinuxCNC's rs274 prints (rs274 -g -t TOOLS PROG OUT) into the lines
# "R|F x y z tool" (rapid or feed, end point in mm, the tool in the spindle)
# that check-plunges.awk reads.  rs274 prints program units with four
# decimals; inches are turned into mm here.  CHANGE_TOOL names a slot of
# the tool table, so the tool is the one SELECT_TOOL chose before it.
BEGIN { scale = 1; tool = 0 }
/USE_LENGTH_UNITS\(CANON_UNITS_INCHES\)/ { scale = 25.4 }
/USE_LENGTH_UNITS\(CANON_UNITS_MM\)/ { scale = 1 }
/SELECT_TOOL\(/ { s = $0; sub(/.*SELECT_TOOL\(/, "", s); sub(/\).*/, "", s); selected = s + 0 }
/CHANGE_TOOL\(/ { tool = selected }
/STRAIGHT_TRAVERSE\(|STRAIGHT_FEED\(/ {
	kind = ($0 ~ /STRAIGHT_TRAVERSE/) ? "R" : "F"
	s = $0; sub(/.*STRAIGHT_[A-Z]*\(/, "", s); sub(/\).*/, "", s)
	n = split(s, v, /, */)
	printf "%s %.6f %.6f %.6f %d\n", kind, v[1] * scale, v[2] * scale, v[3] * scale, tool
}
/ARC_FEED\(|STRAIGHT_PROBE\(|RIGID_TAP\(/ { print "? " $0 }
