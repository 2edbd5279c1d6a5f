#!/bin/sh
# tests/e2e/test_gcode.sh: `plenum gcode` checked by real interpreters
# (issues 6 and 15): LinuxCNC's rs274, with the tool table plenum writes and
# the machine of tests/gcode/machine.var (work zero away from machine zero),
# runs every split and unsplit linuxcnc program to its end, and the npm
# package gcode-toolpath (cncjs) runs the grbl and generic ones; over a
# job's programs every design hole is plunged exactly once at its position
# after the origin shift (0.001 mm), to the expected depth, with the tool of
# its drill loaded.  Each split program starts by rising to the park height,
# names its drill and ends parked; the header's extent, time and hole
# numbers are checked against the interpreter's moves; then shop practice
# (pecks, coolant, breakthrough feed, spot pass, the speed warning), the
# dialects' words and the refusals.  Installed by tools/install-gcode-tools.sh
# (`make test-tools`) into build/tools.
. "$(dirname "$0")/lib.sh"

G=$ROOT/tests/gcode
LCNC=$ROOT/build/tools/linuxcnc
TOOLS=$G/tools.tbl
have_rs274=0
[ -x "$LCNC/usr/bin/rs274" ] && have_rs274=1
have_toolpath=0
command -v node >/dev/null 2>&1 && [ -f "$ROOT/build/tools/node/node_modules/gcode-toolpath/package.json" ] \
	&& have_toolpath=1
# the machine of machine.var: work Z0 is 60 mm below machine Z0, so the
# default park, G53 Z-2, is Z58 in work coordinates, and the G30 position is
# work X250 Y180 Z59
PARK_Z=58

# thickness_mm DESIGN: the sheet thickness the design states, in mm.
thickness_mm() {
	sed -n 's/.*<sheet [^>]*thickness="\([^"]*\)".*/\1/p' "$1" | head -n 1 | awk '{
		v = $0 + 0; u = $0; sub(/^[-+0-9.eE]*/, "", u)
		f = (u == "in") ? 25.4 : (u == "m") ? 1000 : (u == "cm") ? 10 : 1
		printf "%.9f\n", v * f }'
}

# expected DESIGN THICK OX OY [DEPTH] > FILE: the design's holes as
# "x y diameter depth" in mm in the frame of a program whose origin is at
# (OX, OY) mm from the sheet centre; depth = THICK + 0.3 d + 0.5 unless given.
expected() {
	"$PLENUM" convert "$1" -o "$T/expected.tsv" 2> /dev/null || fail "plenum convert $1 failed"
	awk -v t="$2" -v ox="$3" -v oy="$4" -v depth="${5:-}" '{
		d = $3 * 1000
		printf "%.9f %.9f %.9f %.9f\n", $1 * 1000 - ox, $2 * 1000 - oy, d, depth != "" ? depth : t + 0.3 * d + 0.5
	}' "$T/expected.tsv"
}

# rs274_run PROG [TABLE]: runs rs274 on PROG with the tool table TABLE
# (default tests/gcode/tools.tbl), leaving its canonical calls in
# $T/canon.txt; fails on an error or when the program does not reach its end.
rs274_run() {
	if [ $have_rs274 -eq 0 ]; then
		fail "rs274 is not installed in $LCNC (run make test-tools)"
		return 1
	fi
	# rs274 rewrites its parameter file and keeps the tool table in
	# $HOME/.tool.mmap: both stay in $T
	cp "$G/machine.var" "$T/machine.var"
	set +e
	HOME=$T LD_LIBRARY_PATH="$LCNC/usr/lib" "$LCNC/usr/bin/rs274" -g -t "${2:-$TOOLS}" -v "$T/machine.var" \
		"$1" "$T/canon.txt" > "$T/rs274.log" 2>&1
	rc=$?
	if [ $rc -ne 0 ]; then
		fail "rs274 exited $rc on $(basename "$1"): $(grep -v '^executing' "$T/rs274.log" | head -c 300)"
		return 1
	fi
	grep -q 'PROGRAM_END()' "$T/canon.txt" || { fail "$(basename "$1") does not reach M2"; return 1; }
}

# rs274_moves PROG MOVES [TABLE]: runs rs274 on PROG, writes its moves.
rs274_moves() {
	rs274_run "$1" "${3:-}" && awk -f "$G/canon2moves.awk" "$T/canon.txt" > "$2"
}

# toolpath_moves PROG MOVES: runs gcode-toolpath on PROG, writes its moves.
toolpath_moves() {
	if [ $have_toolpath -eq 0 ]; then
		fail "gcode-toolpath is not installed in build/tools/node (run make test-tools)"
		return 1
	fi
	if ! node "$G/toolpath.js" "$1" > "$2" 2> "$T/node.log"; then
		fail "gcode-toolpath failed on $(basename "$1"): $(head -c 300 "$T/node.log")"
		return 1
	fi
}

# plunges HOLES MOVES TOL LATERAL [DUMP [TABLE [AWK-ARGS...]]]: the plunge check.
plunges() {
	holes=$1 moves=$2 tol=$3 lateral=$4 dump=${5:-} table=${6:-$TOOLS}
	shift 4
	[ $# -gt 0 ] && shift
	[ $# -gt 0 ] && shift
	if ! awk -v tol="$tol" -v lateral="$lateral" -v dump="$dump" "$@" -f "$G/check-plunges.awk" \
		"$table" "$holes" "$moves" > "$T/check.log" 2>&1; then
		fail "$(head -c 600 "$T/check.log")"
	fi
}

# agree A B TOL: two plunge dumps name the same plunges in the same order.
agree() {
	if ! paste -d ' ' "$1" "$2" | awk -v tol="$3" '
		function abs(v) { return v < 0 ? -v : v }
		NF != 8 || abs($1 - $5) > tol || abs($2 - $6) > tol || abs($3 - $7) > tol || $4 != $8 { bad++; if (bad == 1) print "differ: " $0 }
		END { exit bad > 0 }' > "$T/agree.log"; then
		fail "programs differ: $(head -c 300 "$T/agree.log")"
	fi
	[ "$(wc -l < "$1")" -eq "$(wc -l < "$2")" ] || fail "the programs plunge a different number of holes"
}

# parts OUT: the split programs written for -o OUT, in the order they run.
parts() {
	stem=${1%.*}
	ext=${1##*.}
	ls "$stem"-*-T*."$ext" 2> /dev/null | sort
}

# starts_and_ends_parked MOVES ZPARK [X0 Y0]: the first move goes in Z alone
# to the park height from where the machine is (rs274: machine zero, work
# 300,200,60; gcode-toolpath: work 0,0,0), before any sideways move, and the
# last move ends at the park height.
starts_and_ends_parked() {
	awk -v zp="$2" -v x0="${3:-0}" -v y0="${4:-0}" 'function abs(v) { return v < 0 ? -v : v }
		NR == 1 { if (abs($2 - x0) > 1e-6 || abs($3 - y0) > 1e-6 || abs($4 - zp) > 0.001) bad = "first move " $0 }
		{ last = $0; lz = $4 }
		END { if (NR == 0) bad = "no moves"; else if (abs(lz - zp) > 0.001) bad = bad " last move " last
		      if (bad != "") { print bad; exit 1 } }' "$1" > "$T/park.log" \
		|| fail "$(basename "$1"): does not start and end at the park height Z$2: $(head -c 200 "$T/park.log")"
}

# table_matches_program TABLE PROG...: the table names exactly the T words
# of the programs, each drill's tool at its diameter.
table_matches_program() {
	table=$1
	shift
	sed -n 's/^T\([0-9]*\) .*/\1/p' "$table" | sort -n > "$T/table.t"
	cat "$@" | grep -v '^[;(]' | grep -o 'T[0-9][0-9]*' | tr -d T | sort -nu > "$T/prog.t"
	cmp -s "$T/table.t" "$T/prog.t" || fail "tool table tools $(tr '\n' ' ' < "$T/table.t") differ from the T words $(tr '\n' ' ' < "$T/prog.t")"
	# the diameter of every drill tool is the one in the standard table
	awk 'FNR == NR { if ($1 ~ /^T/) d[$1] = $4; next }
		function abs(v) { return v < 0 ? -v : v }
		$1 ~ /^T/ && $1 != "T100" && abs(substr($4, 2) - substr(d[$1], 2)) > 1e-4 { print $1 " " $4 " against " d[$1]; bad = 1 }
		END { exit bad }' "$TOOLS" "$table" > "$T/tbl.log" || fail "tool table diameters: $(head -c 200 "$T/tbl.log")"
}

D=$ROOT/designs/default.xml

# --- LinuxCNC through rs274: every example design, split and unsplit ------
for design in "$ROOT"/designs/*.xml; do
	name=$(basename "$design" .xml)
	begin "gcode/rs274-split-$name"
	th=$(thickness_mm "$design")
	mkdir -p "$T/$name"
	run gcode "$design" -o "$T/$name/$name.ngc" --tool-table "$T/$name/tool.tbl"
	expect_status 0
	expect_no_file "$T/$name/$name.ngc"
	expected "$design" "$th" 0 0 > "$T/$name.holes"
	n=$(parts "$T/$name/$name.ngc" | wc -l)
	ntools=$(sed -n 's/^(T[0-9]*: drill #.*/x/p' "$T/$name/$(parts "$T/$name/$name.ngc" | head -n 1 | xargs basename)" | wc -l)
	[ "$n" -gt 1 ] || fail "expected one program per tool, got $n"
	: > "$T/$name.allmoves"
	for p in $(parts "$T/$name/$name.ngc"); do
		if rs274_moves "$p" "$T/part.moves" "$T/$name/tool.tbl"; then
			starts_and_ends_parked "$T/part.moves" $PARK_Z 300 200
			cat "$T/part.moves" >> "$T/$name.allmoves"
			tool=$(sed -n 's/^(program [0-9]* of [0-9]*: tool \([0-9]*\), drill #\([0-9]*\).*/\1 \2/p' "$p")
			set -- $tool
			grep -q "MESSAGE(\" this program: tool $1, drill #$2," "$T/canon.txt" \
				|| fail "$(basename "$p"): no message naming tool $1, drill #$2"
			grep -q 'set Z0 on the stock top with it' "$T/canon.txt" \
				|| fail "$(basename "$p"): the message does not say how to set Z0"
			[ "$(grep -c 'CHANGE_TOOL' "$T/canon.txt")" -eq 1 ] || fail "$(basename "$p"): not one tool change"
			grep -q "^(tool changes: 0 in this program" "$p" || fail "$(basename "$p"): header lacks 0 tool changes"
			# the backing board line gives this drill's depth below the sheet: 0.3 d + 0.5 mm
			awk -v d="$(sed -n 's/^(T[0-9]*: drill #[0-9]*, \([0-9.]*\) mm = .*/\1/p' "$p")" \
				-v b="$(sed -n 's/^(backing board: .* the drills go \([0-9.]*\) mm into it)$/\1/p' "$p")" \
				'BEGIN { e = 0.3 * d + 0.5 - b; exit !(b != "" && e < 0.0001 && e > -0.0001) }' \
				|| fail "$(basename "$p"): the backing board depth is not this drill's"
		fi
	done
	plunges "$T/$name.holes" "$T/$name.allmoves" 0.001 2 "" "$T/$name/tool.tbl"
	table_matches_program "$T/$name/tool.tbl" $(parts "$T/$name/$name.ngc")
	end

	begin "gcode/rs274-unsplit-$name"
	run gcode "$design" --tool-length same -o "$T/$name-one.ngc" --tool-table "$T/$name-one.tbl"
	expect_status 0
	if rs274_moves "$T/$name-one.ngc" "$T/$name-one.moves" "$T/$name-one.tbl"; then
		plunges "$T/$name.holes" "$T/$name-one.moves" 0.001 2 "$T/$name-one.dump" "$T/$name-one.tbl"
		starts_and_ends_parked "$T/$name-one.moves" $PARK_Z 300 200
		nt=$(grep -c '^T[0-9]* M6$' "$T/$name-one.ngc")
		[ "$(grep -c 'CHANGE_TOOL' "$T/canon.txt")" -eq "$nt" ] || fail "not one CHANGE_TOOL per M6"
		grep -q "^(tool changes: $((nt - 1)) in this program" "$T/$name-one.ngc" \
			|| fail "header does not count $((nt - 1)) tool changes"
		# every tool change happens at the park height: the rise before it
		awk -v zp=$PARK_Z '/CHANGE_TOOL/ { if (z < zp - 0.001) { print "tool change at Z" z; exit 1 } }
			/STRAIGHT_TRAVERSE\(|STRAIGHT_FEED\(/ { s = $0; sub(/.*\(/, "", s); split(s, v, /, */); z = v[3] + 0 }' \
			"$T/canon.txt" > "$T/tc.log" || fail "$(head -c 200 "$T/tc.log")"
	fi
	table_matches_program "$T/$name-one.tbl" "$T/$name-one.ngc"
	# split and unsplit programs plunge the same holes in the same order
	[ -f "$T/$name-one.dump" ] && awk -v tol=0.001 -v lateral=2 -v dump="$T/$name-split.dump" \
		-f "$G/check-plunges.awk" "$T/$name/tool.tbl" "$T/$name.holes" "$T/$name.allmoves" > /dev/null 2>&1 \
		&& agree "$T/$name-split.dump" "$T/$name-one.dump" 0.0001
	end
done

begin "gcode/rs274-inch-agrees-with-metric"
run gcode "$D" --tool-length same --units in -o "$T/in.ngc" --tool-table "$T/in.tbl"
expect_status 0
grep -q '^G17 G90 G94 G20$' "$T/in.ngc" || fail "no G20 in the inch program"
grep -q '^T40 P40 Z0 D0.098 ;' "$T/in.tbl" || fail "the inch tool table does not give #40 as D0.098"
expected "$D" 3.175 0 0 > "$T/d.holes"
if rs274_moves "$T/in.ngc" "$T/in.moves" "$T/in.tbl"; then
	# rs274 prints inches with four decimals: 0.00005 in = 0.00127 mm, plus
	# the program's own rounding to 0.00001 in
	plunges "$T/d.holes" "$T/in.moves" 0.0014 2 "$T/in.dump" "$T/in.tbl" -v tunits=25.4
	[ -f "$T/default-one.dump" ] && agree "$T/default-one.dump" "$T/in.dump" 0.0026
fi
end

# --- hole numbers: the same drilling order for every origin --------------
# holes_in_order PROG...: the design hole ids in the order the programs
# drill them, with the template numbers the comments give.
holes_in_order() {
	cat "$@" | sed -n 's/^[(;] *hole \([0-9]*\): drill #[0-9]*, design hole \([0-9]*\).*/\1 \2/p'
}

begin "gcode/rs274-origin-corner"
mkdir -p "$T/corner"
run gcode "$D" --origin corner -o "$T/corner/c.ngc" --tool-table "$T/corner/tool.tbl"
expect_status 0
expected "$D" 3.175 -114.3 -114.3 > "$T/corner.holes"
: > "$T/corner.moves"
for p in $(parts "$T/corner/c.ngc"); do
	rs274_moves "$p" "$T/part.moves" "$T/corner/tool.tbl" && cat "$T/part.moves" >> "$T/corner.moves"
done
plunges "$T/corner.holes" "$T/corner.moves" 0.001 2 "" "$T/corner/tool.tbl"
# every hole lies on the sheet, which is now the first quadrant
awk '$1 <= 0 || $2 <= 0 || $1 >= 228.6 || $2 >= 228.6 { exit 1 }' "$T/corner.holes" \
	|| fail "corner origin puts holes off the first quadrant"
# the corner program drills the holes in the centre program's order, and
# the numbers in its comments run 1, 2, 3, ... as they are drilled
holes_in_order $(parts "$T/default/default.ngc") > "$T/centre.order"
holes_in_order $(parts "$T/corner/c.ngc") > "$T/corner.order"
[ "$(wc -l < "$T/corner.order")" -eq 20 ] || fail "expected 20 hole comments, got $(wc -l < "$T/corner.order")"
cmp -s "$T/centre.order" "$T/corner.order" || fail "the corner origin changes the drilling order or the numbers"
awk '$1 != NR { exit 1 }' "$T/corner.order" || fail "hole numbers do not follow the drilling order"
end

begin "gcode/rs274-origin-point"
run gcode "$D" --tool-length same --origin 10mm,-0.5in -o "$T/point.ngc"
expect_status 0
expected "$D" 3.175 10 -12.7 > "$T/point.holes"
rs274_moves "$T/point.ngc" "$T/point.moves" && plunges "$T/point.holes" "$T/point.moves" 0.001 2
holes_in_order "$T/point.ngc" > "$T/point.order"
cmp -s "$T/centre.order" "$T/point.order" || fail "the point origin changes the drilling order"
end

# --- shop practice ----------------------------------------------------------
begin "gcode/rs274-polycarbonate-practice"
# default.xml is polycarbonate: pecks of one drill diameter, the air blast
# on M8, the feed halved from 0.5 mm above the far face (Z-2.675) down
run gcode "$D" --tool-length same -o "$T/pc.ngc"
expect_status 0
[ "$(grep -c 'G99 G83 .* Q2.4892 ' "$T/pc.ngc")" -eq 3 ] || fail "expected the 3 #40 holes pecked with Q2.4892"
grep -q '^(backing board: clamp the sheet flat on a sacrificial board, MDF or plywood, the drills go 1.6392 mm into it)$' \
	"$T/pc.ngc" || fail "header lacks the backing board"
grep -q 'Highline Plastics, Drilling Holes in Polycarbonate Sheet' "$T/pc.ngc" || fail "header does not name the source"
if rs274_run "$T/pc.ngc"; then
	[ "$(grep -c 'FLOOD_ON()' "$T/canon.txt")" -eq 11 ] || fail "expected M8 with each of the 11 spindle starts"
	# every feed below Z-2.675 runs at half the feed of the pecks above it
	awk 'function abs(v) { return v < 0 ? -v : v }
		/SET_FEED_RATE/ { s = $0; sub(/.*\(/, "", s); f = s + 0 }
		/STRAIGHT_FEED\(/ { s = $0; sub(/.*\(/, "", s); split(s, v, /, */); z = v[3] + 0
			if (z < -2.675 - 1e-6) { slow++; if (abs(f - fast / 2) > 0.051) { print "feed " f " after " fast; bad = 1 } }
			else fast = f }
		END { if (slow != 20) { print slow " slow feeds"; bad = 1 } exit bad }' "$T/canon.txt" > "$T/exit.log" \
		|| fail "breakthrough feed: $(head -c 200 "$T/exit.log")"
	# pecks: a #40 from R2 to Z-2.675 in 2.4892 mm steps is 2 feeds, then the slow one
	awk -f "$G/canon2moves.awk" "$T/canon.txt" > "$T/pc.moves"
	plunges "$T/d.holes" "$T/pc.moves" 0.001 2
fi
run gcode "$D" --tool-length same --coolant mist --peck none --exit-feed 100% -o "$T/pc2.ngc"
expect_status 0
grep -qE 'G83|G99' "$T/pc2.ngc" && fail "--peck none --exit-feed 100% still pecks or finishes slowly"
if rs274_run "$T/pc2.ngc"; then
	grep -q 'FLOOD_ON' "$T/canon.txt" && fail "--coolant mist turns on flood"
	[ "$(grep -c 'MIST_ON()' "$T/canon.txt")" -eq 11 ] || fail "--coolant mist: expected M7 with each spindle start"
fi
run gcode "$ROOT/designs/small.xml" --tool-length same -o "$T/acr.ngc"
expect_status 0
grep -qE 'M7|M8|G83' "$T/acr.ngc" && fail "acrylic by default gets coolant or pecks"
end

begin "gcode/rs274-spot-pass"
mkdir -p "$T/spot"
run gcode "$D" --spot 0.5mm -o "$T/spot/s.ngc" --tool-table "$T/spot/tool.tbl"
expect_status 0
first=$(parts "$T/spot/s.ngc" | head -n 1)
case $first in *-01-T100.ngc) ;; *) fail "the spot pass is not the first program: $first" ;; esac
grep -q '^T100 P100 Z0 D3.175 ;1/8 in 90 deg spot drill$' "$T/spot/tool.tbl" || fail "no spot drill in the tool table"
: > "$T/spot.moves"
for p in $(parts "$T/spot/s.ngc"); do
	rs274_moves "$p" "$T/part.moves" "$T/spot/tool.tbl" && cat "$T/part.moves" >> "$T/spot.moves"
done
plunges "$T/d.holes" "$T/spot.moves" 0.001 2 "" "$T/spot/tool.tbl" -v spot=100 -v spotdepth=0.5
table_matches_program "$T/spot/tool.tbl" $(parts "$T/spot/s.ngc")
# the spot drill visits the holes in template order
[ "$(holes_in_order "$first" | awk '$1 != NR { bad = 1 } END { print NR + 0; exit bad }')" = 20 ] \
	|| fail "the spot pass does not go through holes 1-20 in order"
refuse_spot=$("$PLENUM" gcode "$D" --spot 4mm -o "$T/spot/x.ngc" 2>&1; echo "status $?")
case $refuse_spot in *"spot depth 4.000mm is not between 0 and 5mm"*|*"spot depth 4.000mm is not less than the stock thickness 3.175mm"*"status 1") ;;
	*) fail "--spot 4mm: $refuse_spot" ;; esac
end

begin "gcode/speed-warning"
# a trim router at 12000 rev/min in polycarbonate, whose source asks 17.46 m/min
run gcode "$D" --tool-length same --rpm 12000 -o "$T/router.ngc"
expect_status 0
expect_err "plenum: warning: at 12000 rev/min drills #40-#25 (2.49-3.80 mm) cut at 93.8-143.2 m/min at the rim, 5.4-8.2 times the 17.46 m/min of polycarbonate"
expect_err "a spindle speed of 2232-1463 rev/min keeps to it"
grep -q '^(WARNING: S12000 cuts at 5.4-8.2 times the surface speed of polycarbonate, 17.46 m/min)$' "$T/router.ngc" \
	|| fail "no warning in the header"
run gcode "$D" --tool-length same --rpm 2000 -o "$T/ok.ngc"
expect_status 0
grep -q 'warning' "$T/err" && fail "warned at 2000 rev/min: $(cat "$T/err")"
grep -q 'WARNING' "$T/ok.ngc" && fail "header warns at 2000 rev/min"
end

# --- parking in machine coordinates ---------------------------------------
begin "gcode/rs274-park"
run gcode "$D" --tool-length same --park-z -5mm --park-xy -10mm,-20mm -o "$T/pxy.ngc"
expect_status 0
[ "$(grep -c '^G53 G0 Z-5$' "$T/pxy.ngc")" -eq 12 ] || fail "expected G53 Z-5: the start, 10 tool changes and the end"
[ "$(grep -c '^G53 G0 X-10 Y-20$' "$T/pxy.ngc")" -eq 11 ] || fail "expected G53 X-10 Y-20 at 10 tool changes and the end"
if rs274_moves "$T/pxy.ngc" "$T/pxy.moves"; then
	plunges "$T/d.holes" "$T/pxy.moves" 0.001 2
	tail -n 1 "$T/pxy.moves" | awk '{ exit !($2 == 290 && $3 == 180 && $4 == 55) }' \
		|| fail "does not end parked at machine -10,-20,-5 (work 290,180,55): $(tail -n 1 "$T/pxy.moves")"
fi
run gcode "$D" --tool-length same --park g30 -o "$T/g30.ngc"
expect_status 0
[ "$(grep -c '^G91 G30 Z0$' "$T/g30.ngc")" -eq 12 ] || fail "expected G91 G30 Z0 at the start, 10 tool changes and the end"
if rs274_moves "$T/g30.ngc" "$T/g30.moves"; then
	plunges "$T/d.holes" "$T/g30.moves" 0.001 2
	tail -n 1 "$T/g30.moves" | awk '{ exit !($2 == 250 && $3 == 180 && $4 == 59) }' \
		|| fail "does not end at the G30 position (work 250,180,59): $(tail -n 1 "$T/g30.moves")"
	# rs274 starts at machine zero, work 300,200,60: first Z alone goes to the G30 height
	awk '$2 != 300 || $3 != 200 || $4 != 60 { print; exit }' "$T/g30.moves" | awk '{ exit !($2 == 300 && $3 == 200 && $4 == 59) }' \
		|| fail "does not start by rising straight to the G30 height: $(head -n 1 "$T/g30.moves")"
fi
run gcode "$D" --tool-length same --park work --change-z 40mm -o "$T/work.ngc"
expect_status 0
grep -q 'G53\|G30' "$T/work.ngc" && fail "--park work uses machine coordinates"
rs274_moves "$T/work.ngc" "$T/work.moves" && starts_and_ends_parked "$T/work.moves" 40 300 200
end

# --- the header: extent, path length, time -----------------------------------
begin "gcode/header-extent-and-time"
run gcode "$D" --tool-length same -o "$T/h.ngc"
expect_status 0
for text in "(plenum " "gcode: design default, 20 holes)" "(dialect linuxcnc, units mm)" \
	"(origin X0 Y0 at the sheet centre, Z0 on the stock top)" "stock thickness 3.175 mm" \
	"(T40: drill #40, 2.4892 mm = 0.0980 in, 3 holes, depth 4.4218 mm" \
	"(T27: drill #27, 3.6576 mm = 0.1440 in, 5 holes" "(T25: drill #25, 3.7973 mm = 0.1495 in, 1 hole," \
	"(tool lengths: the same stick-out for every drill" "(park: G53 Z-2, machine coordinates" \
	"(tool changes: 10 in this program"; do
	grep -qF -- "$text" "$T/h.ngc" || fail "header lacks '$text'"
done
# the extent: the hole centres' range, computed here from the TSV
"$PLENUM" convert "$D" -o "$T/extent.tsv" 2> /dev/null
want=$(awk 'NR == 1 { a = b = $1; c = e = $2 }
	{ if ($1 < a) a = $1; if ($1 > b) b = $1; if ($2 < c) c = $2; if ($2 > e) e = $2 }
	END { printf "%.4f %.4f %.4f %.4f\n", a * 1000, b * 1000, c * 1000, e * 1000 }' "$T/extent.tsv")
got=$(sed -n 's/^(job extent X \([-0-9.]*\) to \([-0-9.]*\), Y \([-0-9.]*\) to \([-0-9.]*\) mm: the hole centres)$/\1 \2 \3 \4/p' "$T/h.ngc")
[ -n "$got" ] || fail "no job extent in the header"
echo "$want $got" | awk '{ for (i = 1; i <= 4; i++) if ($i - $(i + 4) > 0.0001 || $(i + 4) - $i > 0.0001) exit 1 }' \
	|| fail "extent $got, expected $want"
hdr=$(sed -n 's/^(rapid path \([0-9.]*\) mm, design order \([0-9.]*\) mm, .*/\1 \2/p' "$T/h.ngc")
[ -n "$hdr" ] || fail "no rapid path line in the header"
set -- $hdr
path=${1:-0}
dorder=${2:-0}
expect_err "rapid path $path mm, design order $dorder mm"
# the design's own order, tools smallest first, computed here from the TSV
"$PLENUM" convert "$D" -o "$T/expected.tsv" 2> /dev/null
mine=$(awk '{ n++; x[n] = $1 * 1000; y[n] = $2 * 1000; d[n] = $3 }
	END {
		m = 0
		for (i = 1; i <= n; i++) { if (!(d[i] in seen)) { seen[d[i]] = 1; u[++m] = d[i] } }
		for (i = 1; i <= m; i++) for (j = i + 1; j <= m; j++) if (u[j] < u[i]) { t = u[i]; u[i] = u[j]; u[j] = t }
		cx = 0; cy = 0; len = 0
		for (k = 1; k <= m; k++) for (i = 1; i <= n; i++) if (d[i] == u[k]) {
			len += sqrt((x[i] - cx) ^ 2 + (y[i] - cy) ^ 2); cx = x[i]; cy = y[i] }
		printf "%.2f\n", len }' "$T/expected.tsv")
near "$mine" "$dorder" 0.011 || fail "design-order path $dorder mm in the header, $mine mm measured here"
if rs274_run "$T/h.ngc"; then
	awk -f "$G/canon2moves.awk" "$T/canon.txt" > "$T/h.moves"
	# the rapid path the interpreter travels in X and Y, from X0 Y0
	# (rs274 starts at machine zero: the first move, the rise, is left out)
	walked=$(awk 'NR == 1 { px = 0; py = 0; next } { len += sqrt(($2 - px) ^ 2 + ($3 - py) ^ 2); px = $2; py = $3 }
		END { printf "%.4f\n", len }' "$T/h.moves")
	near "$walked" "$path" 0.011 || fail "rs274 travels $walked mm in X and Y, the header says $path mm"
	awk -v p="$path" -v d="$dorder" 'BEGIN { exit !(p < d) }' || fail "the optimised path $path is not shorter than $dorder"
	# the time: feeds at their rates, rapids at 1000 mm/min, dwells; a move
	# to or from the park height counts in X and Y only, from X0 Y0 on
	t=$(awk -v safe=5 -v rapid=1000 'function abs(v) { return v < 0 ? -v : v }
		/SET_FEED_RATE/ { s = $0; sub(/.*\(/, "", s); f = s + 0 }
		/DWELL\(/ { s = $0; sub(/.*\(/, "", s); dw += s + 0 }
		/STRAIGHT_TRAVERSE\(|STRAIGHT_FEED\(/ { s = $0; sub(/.*\(/, "", s); split(s, v, /, */)
			x = v[1]; y = v[2]; z = v[3]
			if (!started) { started = 1; px = 0; py = 0; pz = z; next }
			dz = (z > safe + 1e-6 || pz > safe + 1e-6) ? 0 : z - pz
			d = sqrt((x - px) ^ 2 + (y - py) ^ 2 + dz ^ 2)
			if ($0 ~ /FEED\(/) cut += d / f * 60; else rap += d / rapid * 60
			px = x; py = y; pz = z }
		END { printf "%.0f %.0f %.0f %.0f\n", cut + rap + dw, cut, rap, dw }' "$T/canon.txt")
	set -- $t
	hdr_t=$(sed -n 's/^(estimated time \(.*\): cutting \(.*\), rapids \(.*\) at 1000 mm\/min, dwells \(.*\), not counted: .*/\1|\2|\3|\4/p' "$T/h.ngc")
	[ -n "$hdr_t" ] || fail "no estimated time at 1000 mm/min in the header"
	secs() { echo "$1" | awk '{ if ($2 == "min") print $1 * 60 + $3; else print $1 }'; }
	i=0
	for part in $(echo "$hdr_t" | tr ' |' '_ '); do
		i=$((i + 1))
		h=$(secs "$(echo "$part" | tr _ ' ')")
		eval "want_t=\${$i}"
		near "$h" "$want_t" 1 || fail "estimated time part $i: header ${h}s, rs274's moves ${want_t}s"
	done
	[ "$1" -gt 60 ] || fail "an estimate of $1 s for 20 holes is implausible"
fi
# the stated rapid rate changes the rapids' share only
run gcode "$D" --tool-length same --rapid-rate 2000mm/min -o "$T/h2.ngc"
expect_status 0
grep -q '^(estimated time .* at 2000 mm/min' "$T/h2.ngc" || fail "--rapid-rate 2000mm/min is not stated"
end

# --- GRBL and generic through gcode-toolpath ------------------------------
begin "gcode/toolpath-grbl-split"
mkdir -p "$T/grbl"
run gcode "$D" --dialect grbl -o "$T/grbl/g.nc"
expect_status 0
expect_no_file "$T/grbl/g.nc"
[ "$(parts "$T/grbl/g.nc" | wc -l)" -eq 11 ] || fail "grbl: expected 11 programs, one per tool"
: > "$T/grbl.moves"
for p in $(parts "$T/grbl/g.nc"); do
	# runnable as written: no words GRBL rejects, no pause
	grep -nE 'G8[0-9]|M6|G43|M0|%|\(' "$p" > "$T/bad" && fail "$(basename "$p"): $(head -c 200 "$T/bad")"
	sed -n '/^G17/,$p' "$p" | grep -v '^;' | sed -n 2,3p | tr '\n' ' ' | grep -q '^M5 M9 G53 G0 Z-2 $' \
		|| fail "$(basename "$p"): does not start with M5 M9 and G53 G0 Z-2"
	tail -n 3 "$p" | tr '\n' ' ' | grep -q '^M5 M9 G53 G0 Z-2 M2 $' || fail "$(basename "$p"): does not end parked"
	grep -q '^; this program: tool [0-9]*, drill #[0-9]*, [0-9.]* mm. Before it runs: load it and set Z0 on the stock top with it$' "$p" \
		|| fail "$(basename "$p"): does not say which drill to load and how to set Z0"
	if toolpath_moves "$p" "$T/part.moves"; then
		starts_and_ends_parked "$T/part.moves" $PARK_Z
		cat "$T/part.moves" >> "$T/grbl.moves"
	fi
done
plunges "$T/d.holes" "$T/grbl.moves" 0.001 2 "$T/grbl.dump"
[ -f "$T/default-one.dump" ] && agree "$T/default-one.dump" "$T/grbl.dump" 0.0001
end

begin "gcode/toolpath-grbl-inch-corner"
mkdir -p "$T/grbl-in"
run gcode "$D" --dialect grbl --units in --origin corner -o "$T/grbl-in/g.nc"
expect_status 0
: > "$T/grbl-in.moves"
for p in $(parts "$T/grbl-in/g.nc"); do
	toolpath_moves "$p" "$T/part.moves" && cat "$T/part.moves" >> "$T/grbl-in.moves"
done
plunges "$T/corner.holes" "$T/grbl-in.moves" 0.001 2
end

begin "gcode/toolpath-grbl-same-stickout"
run gcode "$D" --dialect grbl --tool-length same -o "$T/grbl-one.nc"
expect_status 0
grep -nE 'G8[0-9]|M6|G43|%|\(' "$T/grbl-one.nc" > "$T/bad" && fail "$(head -c 200 "$T/bad")"
[ "$(grep -c '^M0 ; load drill tool [0-9]*, drill #[0-9]*, .* at the same stick-out as the first drill, then resume$' "$T/grbl-one.nc")" -eq 10 ] \
	|| fail "expected an M0 at each of the 10 tool changes"
grep -B4 '^T36$' "$T/grbl-one.nc" | tr '\n' ' ' | grep -q 'M5 M9 G53 G0 Z-2 ' || fail "no M5, M9 and rise before a tool change"
toolpath_moves "$T/grbl-one.nc" "$T/grbl-one.moves" && plunges "$T/d.holes" "$T/grbl-one.moves" 0.001 2
end

begin "gcode/toolpath-grbl-keep-m6"
run gcode "$D" --dialect grbl --keep-m6 -o "$T/grbl-m6.nc"
expect_status 0
[ "$(grep -c '^T[0-9]* M6$' "$T/grbl-m6.nc")" -eq 11 ] || fail "--keep-m6: expected T M6 for each of 11 tools"
grep -q '^M0' "$T/grbl-m6.nc" && fail "--keep-m6 still pauses with M0"
grep -q '^; tool change: load tool 36, drill #36, 2.7051 mm, and set Z0 on the stock top with it$' "$T/grbl-m6.nc" \
	|| fail "--keep-m6: the tool change does not say to set Z0"
toolpath_moves "$T/grbl-m6.nc" "$T/grbl-m6.moves" && plunges "$T/d.holes" "$T/grbl-m6.moves" 0.001 2
end

begin "gcode/toolpath-grbl-park"
run gcode "$D" --dialect grbl --tool-length same --park g30 -o "$T/grbl-g30.nc"
expect_status 0
if toolpath_moves "$T/grbl-g30.nc" "$T/grbl-g30.moves"; then
	plunges "$T/d.holes" "$T/grbl-g30.moves" 0.001 2
	tail -n 1 "$T/grbl-g30.moves" | awk '{ exit !($2 == 250 && $3 == 180 && $4 == 59) }' \
		|| fail "does not end at the G30 position: $(tail -n 1 "$T/grbl-g30.moves")"
fi
run gcode "$D" --dialect grbl --tool-length same --park work -o "$T/grbl-work.nc"
expect_status 0
toolpath_moves "$T/grbl-work.nc" "$T/grbl-work.moves" && starts_and_ends_parked "$T/grbl-work.moves" 25
end

begin "gcode/toolpath-generic"
run gcode "$ROOT/designs/small.xml" --dialect generic -o "$T/generic.ngc"
expect_status 0
expected "$ROOT/designs/small.xml" 3.175 0 0 > "$T/small.holes"
toolpath_moves "$T/generic.ngc" "$T/generic.moves" && plunges "$T/small.holes" "$T/generic.moves" 0.001 2
[ "$(grep -c '^T[0-9]* M6$' "$T/generic.ngc")" -eq 5 ] || fail "generic: expected T M6 for each of 5 tools"
grep -qE 'G8[0-9]|G43|^%' "$T/generic.ngc" && fail "generic: canned cycles, G43 or % in the program"
end

begin "gcode/toolpath-generic-no-m6"
mkdir -p "$T/gen"
run gcode "$ROOT/designs/small.xml" --dialect generic --no-m6 --units in -o "$T/gen/n.tap"
expect_status 0
[ "$(parts "$T/gen/n.tap" | wc -l)" -eq 5 ] || fail "generic --no-m6 with touch-off: expected 5 programs"
: > "$T/gen.moves"
for p in $(parts "$T/gen/n.tap"); do
	grep -q 'M6' "$p" && fail "--no-m6 program contains M6"
	toolpath_moves "$p" "$T/part.moves" && cat "$T/part.moves" >> "$T/gen.moves"
done
plunges "$T/small.holes" "$T/gen.moves" 0.001 2
end

begin "gcode/rs274-no-m6"
run gcode "$D" --no-m6 --tool-length same -o "$T/lnom6.ngc"
expect_status 0
grep -qE 'M6|G43' "$T/lnom6.ngc" && fail "--no-m6 program contains M6 or G43"
[ "$(grep -c '^M0 (load drill tool' "$T/lnom6.ngc")" -eq 10 ] || fail "--no-m6: expected an M0 pause at each of 10 tool changes"
if rs274_moves "$T/lnom6.ngc" "$T/lnom6.moves"; then
	awk '$5 != 0 { bad = 1 } END { exit bad }' "$T/lnom6.moves" || fail "a tool was changed without M6"
	grep -c '^F' "$T/lnom6.moves" | awk '{ exit !($1 >= 40) }' || fail "too few feeds"
fi
end

begin "gcode/rs274-peck-depth-material"
run gcode "$D" --tool-length same --peck 1mm --safe-z 6mm --retract-z 1.5mm -o "$T/peck.ngc"
expect_status 0
[ "$(grep -c 'G99 G83 .* Q1 ' "$T/peck.ngc")" -eq 20 ] || fail "expected a G83 cycle with Q1 for each of 20 holes"
rs274_moves "$T/peck.ngc" "$T/peck.moves" && plunges "$T/d.holes" "$T/peck.moves" 0.001 1.5
run gcode "$D" --tool-length same --depth 4mm --material acrylic -o "$T/depth.ngc"
expect_status 0
expected "$D" 3.175 0 0 4 > "$T/depth.holes"
rs274_moves "$T/depth.ngc" "$T/depth.moves" && plunges "$T/depth.holes" "$T/depth.moves" 0.001 2
# acrylic: 20 m/min at the rim of a #40 (2.4892 mm) is 2557.53 rev/min, 0.1 mm/rev
sed -n '/^T40 M6$/,/^T37 M6$/p' "$T/depth.ngc" | grep -q '^S2558 M3$' || fail "T40 is not run at S2558"
grep -q 'G81 .* F255.8$' "$T/depth.ngc" || fail "the #40 feed is not 255.8 mm/min"
end

begin "gcode/split-choices"
# --split with drills at one stick-out: a program each, Z0 kept after the first
mkdir -p "$T/same"
run gcode "$D" --split --tool-length same -o "$T/same/s.ngc"
expect_status 0
[ "$(parts "$T/same/s.ngc" | wc -l)" -eq 11 ] || fail "--split: expected 11 programs"
grep -q '^(MSG, this program: tool 37, drill #37, 2.6416 mm. Before it runs: load it at the same stick-out as the first drill, Z0 stays)$' \
	"$T/same/s-02-T37.ngc" || fail "--split --tool-length same: program 2 does not keep Z0"
# a design of one drill is one program under the name -o gives
sed 's/ drill="#[0-9]*"/ drill="#40"/' "$ROOT/designs/small.xml" > "$T/one-drill.xml"
mkdir -p "$T/onedrill"
run gcode "$T/one-drill.xml" -o "$T/onedrill/o.ngc"
expect_status 0
[ "$(ls "$T/onedrill")" = "o.ngc" ] || fail "one drill: wrote $(ls "$T/onedrill" | tr '\n' ' ')"
grep -q '^(tool changes: 0 in this program' "$T/onedrill/o.ngc" || fail "one drill: the header counts tool changes"
rs274_moves "$T/onedrill/o.ngc" "$T/onedrill.moves" && starts_and_ends_parked "$T/onedrill.moves" $PARK_Z 300 200
end

begin "gcode/stdout"
run gcode "$ROOT/designs/small.xml" --dialect grbl --tool-length same -o -
expect_status 0
grep -q '^G17 G90 G94 G21$' "$T/out" || fail "no program on standard output"
expect_err "5 holes with 5 tools (grbl)"
run gcode "$ROOT/designs/small.xml" --dialect grbl -o -
expect_status 2
expect_err "5 programs, one per tool, cannot go to standard output"
end

begin "gcode/deterministic"
run gcode "$D" --tool-length same -o "$T/again.ngc"
expect_status 0
cmp -s "$T/again.ngc" "$T/h.ngc" || fail "two runs wrote different programs"
end

# --- refusals: exit 1, a clear message, no file ---------------------------
# refuse NAME MESSAGE ARGS...: exit 1, stderr names the problem, no output
# file (nor split part) is created and an existing one is left as it was.
refuse() {
	name=$1
	msg=$2
	shift 2
	begin "gcode/refuse-$name"
	mkdir -p "$T/refused"
	run gcode "$@" -o "$T/refused/r.ngc" --tool-table "$T/refused/tool.tbl"
	expect_status 1
	expect_err "$msg"
	[ -z "$(ls "$T/refused")" ] || fail "a refused run wrote $(ls "$T/refused" | tr '\n' ' ')"
	echo "old program" > "$T/kept.ngc"
	run gcode "$@" --tool-length same -o "$T/kept.ngc"
	expect_status 1
	[ "$(cat "$T/kept.ngc")" = "old program" ] || fail "a refused run changed an existing file"
	rm -f "$T/kept.ngc"
	expect_no_crash
	end
}
refuse safe-z-zero "safe height 0.000mm is at or below the stock top" "$D" --safe-z 0mm
refuse safe-z-below "safe height -1.000mm is at or below the stock top" "$D" --safe-z -1mm
refuse retract-z-zero "retract height 0.000mm is at or below the stock top" "$D" --retract-z 0in
refuse retract-above-safe "is above the safe height" "$D" --retract-z 6mm
refuse change-below-safe "tool change height 3.000mm is below the safe height" "$D" --change-z 3mm
refuse depth-3x "more than 3 x the stock thickness 3.175mm" "$D" --depth 9.6mm
refuse depth-thin-stock "more than 3 x the stock thickness 0.500mm" "$D" --thickness 0.5mm
refuse rpm-high "--rpm 70000 is outside the sane range 100-60000" "$D" --rpm 70000
refuse rpm-low "--rpm 50 is outside the sane range" "$D" --rpm 50
refuse feed-high "--feed 6000mm/min is outside the sane range 1-5000 mm/min" "$D" --feed 6000mm/min
refuse feed-low "--feed 0.5mm/min is outside the sane range" "$D" --feed 0.5mm/min
refuse feed-computed "for drill #40 is outside the sane range" "$D" --material acrylic --rpm 59000
refuse depth-zero "--depth must be a positive length" "$D" --depth 0mm
refuse exit-feed-zero "--exit-feed 0% is not a fraction of the feed between 0 and 1" "$D" --exit-feed 0%
refuse spot-too-deep "spot depth 3.500mm is not less than the stock thickness 3.175mm" "$D" --spot 3.5mm
refuse park-absurd "the park position is absurd" "$D" --park-z 10m
refuse rapid-slow "--rapid-rate 0.1mm/min is outside the sane range" "$D" --rapid-rate 0.1mm/min

begin "gcode/refuse-half-a-job"
# the third program cannot be written: the job is written whole or not at all
mkdir -p "$T/half/p-3-T32.ngc"
run gcode "$ROOT/designs/small.xml" -o "$T/half/p.ngc" --tool-table "$T/half/tool.tbl"
expect_status 1
expect_err "removed the 2 programs of this job already written"
[ "$(ls "$T/half")" = "p-3-T32.ngc" ] || fail "a failed job left $(ls "$T/half" | tr '\n' ' ')"
mkdir -p "$T/half2/tool.tbl"
run gcode "$ROOT/designs/small.xml" -o "$T/half2/p.ngc" --tool-table "$T/half2/tool.tbl"
expect_status 1
[ "$(ls "$T/half2")" = "tool.tbl" ] || fail "a job whose tool table failed left $(ls "$T/half2" | tr '\n' ' ')"
expect_no_crash
end

sed 's|<hole id="5" x="[^"]*" y="[^"]*"|<hole id="5" x="5in" y="0in"|' "$ROOT/designs/small.xml" > "$T/outside.xml"
refuse hole-outside-sheet "hole 5 at (127.000mm, 0.000mm) with drill #25 lies outside the 228.600mm x 228.600mm sheet" "$T/outside.xml"
sed 's|<hole id="5" x="[^"]*" y="[^"]*"|<hole id="5" x="0.1in" y="0in"|' "$ROOT/designs/small.xml" > "$T/close.xml"
refuse invalid-design "design 'small' is invalid" "$T/close.xml"
refuse missing-design "missing.xml" "$T/missing.xml"

# --- usage errors: exit 2 --------------------------------------------------
begin "gcode/usage"
run gcode "$D" --dialect mach3 -o "$T/u.ngc"
expect_status 2
expect_err "linuxcnc, grbl or generic"
run gcode "$D"
expect_status 2
expect_err "-o OUT.ngc is required"
run gcode -o "$T/u.ngc"
expect_status 2
run gcode "$D" --units cm -o "$T/u.ngc"
expect_status 2
run gcode "$D" --safe-z 5 -o "$T/u.ngc"
expect_status 2
expect_err "--safe-z: '5' has no unit"
run gcode "$D" --feed 100 -o "$T/u.ngc"
expect_status 2
run gcode "$D" --origin left -o "$T/u.ngc"
expect_status 2
run gcode "$D" --no-split -o "$T/u.ngc"
expect_status 2
expect_err "--no-split: 11 drills touched off one by one need a program each"
run gcode "$D" --tool-length long -o "$T/u.ngc"
expect_status 2
expect_err "use touch-off or same"
run gcode "$D" --park g28 -o "$T/u.ngc"
expect_status 2
run gcode "$D" --coolant oil -o "$T/u.ngc"
expect_status 2
run gcode "$D" --keep-m6 --no-m6 -o "$T/u.ngc"
expect_status 2
expect_no_file "$T/u.ngc"
[ -z "$(ls "$T"/u-* 2> /dev/null)" ] || fail "a usage error wrote programs"
run gcode --help
expect_status 0
for opt in --dialect --units --origin --thickness --depth --safe-z --retract-z --change-z --peck \
	--material --rpm --feed --no-m6 --keep-m6 --split --no-split --tool-length --tool-table --park \
	--park-z --park-xy --coolant --exit-feed --spot --rapid-rate; do
	expect_out "$opt"
done
end

# A metric twist drill is named as a maker buys it, 2.5mm, never by its
# tool code (125).
begin gcode/metric-drill-names
"$PLENUM" convert "$ROOT/designs/small.xml" -o - | sed 's/drill="#40"/drill="2.5mm"/; s/drills="#40-#25"/drills="#40-#25,2.5mm"/' > "$T/metric.xml"
run gcode "$T/metric.xml" --tool-length same -o "$T/metric.ngc" --tool-table "$T/metric.tbl"
expect_status 0
grep -q "(T125: drill 2.5mm, 2.5 mm" "$T/metric.ngc" || fail "no 2.5mm in the tool list: $(grep T125 "$T/metric.ngc" | head -2)"
grep -q "drill #125" "$T/metric.ngc" "$T/metric.tbl" && fail "a metric drill named by its code"
grep -q "^T125 P125 Z0 D2.5 ;drill 2.5mm" "$T/metric.tbl" || fail "tool table: $(grep T125 "$T/metric.tbl")"
end
