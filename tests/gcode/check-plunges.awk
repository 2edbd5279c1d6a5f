# tests/gcode/check-plunges.awk: checks a drilling program's moves against
# the holes it must drill.
#   awk -v tol=MM -v lateral=MM [-v dump=FILE] [-v tunits=25.4] [-v spot=T -v spotdepth=MM]
#       -f check-plunges.awk TOOLS HOLES MOVES
# TOOLS  a LinuxCNC tool table (tests/gcode/tools.tbl, or one plenum wrote:
#        T<n> ... D<diameter>, in mm unless tunits gives mm per table unit)
# HOLES  one hole a line: x y diameter depth, mm, in the program's frame
# MOVES  "R|F x y z tool" lines (canon2moves.awk, toolpath.js)
# A plunge is the cutting (feed below Z0) done at one X,Y between two
# sideways moves; it reaches its bottom once (pecks retract and come back
# only to cut deeper).  Every hole must be plunged exactly once, within tol of
# its position and depth, with a tool whose diameter is the hole's; no move
# may go sideways below `lateral` (the retract height), no feed below Z0 may
# move sideways, and no rapid may enter stock not yet cut.  With spot, the
# plunges of tool `spot` are a pass of their own: every hole spotted exactly
# once, spotdepth deep.  Prints "ok N" or the problems and exits 1.  dump
# receives the plunges "x y z tool" (the spot pass's too).
function abs(v) { return v < 0 ? -v : v }
function problem(msg) { if (++nerr <= 10) print "check-plunges: " msg; }
FNR == 1 { part++ }
part == 1 && $1 ~ /^T[0-9]+$/ {
	t = substr($1, 2) + 0
	for (i = 2; i <= NF; i++) if ($i ~ /^D[0-9.]+$/) diam[t] = substr($i, 2) * (tunits ? tunits : 1)
	next
}
part == 2 && NF >= 4 { n++; hx[n] = $1; hy[n] = $2; hd[n] = $3; hz[n] = -$4; next }
part == 3 {
	moves++
	if ($1 == "?") { problem("a move that is neither a straight rapid nor a feed: " $0); next }
	x = $2 + 0; y = $3 + 0; z = $4 + 0; tool = $5 + 0
	# the first move starts wherever the machine was: no side to judge
	side = moves > 1 && (abs(x - px) > 1e-7 || abs(y - py) > 1e-7)
	if (side) {
		if (pz < lateral - 1e-6 || z < lateral - 1e-6)
			problem(sprintf("sideways move to %g,%g at Z %g, below the retract height %g", x, y, (pz < z ? pz : z), lateral))
		inhole = 0
	}
	if ($1 == "F" && z < 0) {
		if (side) problem(sprintf("feed below Z0 moves sideways to %g,%g", x, y))
		if (!inhole) { np++; px_[np] = x; py_[np] = y; pz_[np] = z; pt_[np] = tool; nb_[np] = 1; inhole = 1 }
		else if (z < pz_[np] - 1e-7) { pz_[np] = z; nb_[np] = 1 }
		else if (z <= pz_[np] + 1e-7) nb_[np]++
		if (tool != pt_[np]) problem(sprintf("tool changed inside the hole at %g,%g", x, y))
	} else if ($1 == "R" && z < 0 && (!inhole || z < pz_[np] - 1e-7)) {
		problem(sprintf("rapid to %g,%g,%g into stock not yet cut", x, y, z))
	}
	px = x; py = y; pz = z
}
END {
	if (moves == 0) problem("no moves")
	for (p = 1; p <= np; p++) {
		if (spot != "" && pt_[p] == spot + 0) {
			if (dump != "") printf "%.6f %.6f %.6f %d\n", px_[p], py_[p], pz_[p], pt_[p] > dump
			best = 0; bestd = 1e30
			for (h = 1; h <= n; h++) {
				d = abs(px_[p] - hx[h]) + abs(py_[p] - hy[h])
				if (d < bestd) { bestd = d; best = h }
			}
			if (!best || abs(px_[p] - hx[best]) > tol || abs(py_[p] - hy[best]) > tol)
				problem(sprintf("spot at %g,%g matches no hole (nearest off by %g mm)", px_[p], py_[p], bestd))
			else if (spotted[best]++)
				problem(sprintf("hole %d is spotted more than once", best))
			else if (abs(pz_[p] + spotdepth) > tol)
				problem(sprintf("hole %d is spotted to Z %g, expected %g", best, pz_[p], -spotdepth))
			continue
		}
		best = 0; bestd = 1e30
		for (h = 1; h <= n; h++) {
			d = abs(px_[p] - hx[h]) + abs(py_[p] - hy[h])
			if (d < bestd) { bestd = d; best = h }
		}
		if (nb_[p] > 1) problem(sprintf("the plunge at %g,%g reaches its bottom %d times", px_[p], py_[p], nb_[p]))
		if (dump != "") printf "%.6f %.6f %.6f %d\n", px_[p], py_[p], pz_[p], pt_[p] > dump
		if (!best || abs(px_[p] - hx[best]) > tol || abs(py_[p] - hy[best]) > tol) {
			problem(sprintf("plunge at %g,%g matches no hole (nearest off by %g mm)", px_[p], py_[p], bestd))
			continue
		}
		if (done[best]++) problem(sprintf("hole %d at %g,%g is drilled more than once", best, hx[best], hy[best]))
		if (abs(pz_[p] - hz[best]) > tol)
			problem(sprintf("hole %d at %g,%g is drilled to Z %g, expected %g", best, hx[best], hy[best], pz_[p], hz[best]))
		if (!(pt_[p] in diam))
			problem(sprintf("hole %d is drilled with tool %d, which is not in the tool table", best, pt_[p]))
		else if (abs(diam[pt_[p]] - hd[best]) > 1e-3)
			problem(sprintf("hole %d (%.4f mm) is drilled with tool %d of %.4f mm", best, hd[best], pt_[p], diam[pt_[p]]))
	}
	for (h = 1; h <= n; h++) {
		if (!done[h]) problem(sprintf("hole %d at %g,%g is never drilled", h, hx[h], hy[h]))
		if (spot != "" && !spotted[h]) problem(sprintf("hole %d at %g,%g is never spotted", h, hx[h], hy[h]))
	}
	if (n == 0) problem("no holes expected")
	if (nerr) exit 1
	print "ok " np
}
