#!/bin/sh
# tests/e2e/test_export.sh: `plenum export` read back by real readers.  The
# DXF through ezdxf (every CIRCLE at its hole within 0.001 mm, on its
# drill's layer, of its drill's diameter), the Excellon through
# @tracespace/parser (the same tools and holes) and gerbv, the holes-only SVG
# through `inkscape --query-all` (each circle found where its hole is) and
# through plenum itself (the same design), the CSV against the design; bad
# requests refused with nothing written.  The readers are installed by
# tools/install-deps.sh test (`make test-tools`).
. "$(dirname "$0")/lib.sh"

PY=/usr/bin/python3
TP=$ROOT/build/tools/tracespace
D=$ROOT/designs/default.xml
# a design with metric drills and a disc, to cover both kinds of drill
sed -e 's/drills="#40-#25"/drills="#40,#30,2.5mm,3.0mm"/' \
	-e 's/drill="#[23][0-9]"/drill="2.5mm"/' -e 's/drill="#40"/drill="3.0mm"/' \
	"$D" > "$T/metric.xml"

# holes FILE: "id x_mm y_mm drill diameter_mm" for each hole, from the design
# as plenum writes it (so the check does not depend on the exporter).
holes() {
	"$PLENUM" convert "$1" -o "$T/holes.tsv" --format tsv > /dev/null 2>&1
	awk -v f="$1" 'BEGIN { OFS = " " } { print NR, $1 * 1000, $2 * 1000, $3 * 1000 }' "$T/holes.tsv"
}

for design in "$D" "$T/metric.xml"; do
	tag=$(basename "$design" .xml)

	begin "dxf_ezdxf_$tag"
	if ! $PY -c 'import ezdxf' 2>/dev/null; then
		fail "ezdxf is not installed (python3-ezdxf; run make test-tools)"
	else
		run export "$design" -o "$T/$tag.dxf"
		expect_status 0
		run convert "$design" -o "$T/$tag-src.xml"
		$PY - "$T/$tag.dxf" "$T/$tag-src.xml" > "$T/dxf.out" 2>&1 <<'PYEOF'
import sys, re, ezdxf
from ezdxf import recover
doc, auditor = recover.readfile(sys.argv[1])
assert not auditor.has_errors, [str(e) for e in auditor.errors]
assert doc.header.get('$INSUNITS') == 4, 'not in mm'
src = open(sys.argv[2]).read()
def mm(v):
    m = re.fullmatch(r'([-+0-9.eE]+)(mm|in|m|cm)', v)
    return float(m.group(1)) * {'mm': 1, 'in': 25.4, 'm': 1000, 'cm': 10}[m.group(2)]
nums = {40: .0980, 39: .0995, 38: .1015, 37: .1040, 36: .1065, 35: .1100, 34: .1110, 33: .1130,
        32: .1160, 31: .1200, 30: .1285, 29: .1360, 28: .1405, 27: .1440, 26: .1470, 25: .1495}
holes = []
for h in re.finditer(r'<hole id="(\d+)" x="([^"]+)" y="([^"]+)" drill="([^"]+)"', src):
    dr = h.group(4)
    if dr.startswith('#'):
        layer, dia = 'DRILL_%d' % int(dr[1:]), nums[int(dr[1:])] * 25.4
    else:
        t = round(float(dr[:-2]) * 10)
        layer, dia = 'DRILL_%d_%dMM' % (t // 10, t % 10), t / 10
    holes.append((int(h.group(1)), mm(h.group(2)), mm(h.group(3)), layer, dia))
circles = list(doc.modelspace().query('CIRCLE'))
assert len(circles) == len(holes), '%d circles for %d holes' % (len(circles), len(holes))
worst = 0
for hid, x, y, layer, dia in holes:
    near = [c for c in circles if abs(c.dxf.center.x - x) <= 0.001 and abs(c.dxf.center.y - y) <= 0.001]
    assert len(near) == 1, 'hole %d at (%.4f, %.4f): %d circles there' % (hid, x, y, len(near))
    c = near[0]
    assert c.dxf.layer == layer, 'hole %d on layer %s, not %s' % (hid, c.dxf.layer, layer)
    assert abs(2 * c.dxf.radius - dia) <= 0.001, 'hole %d diameter %.4f, not %.4f' % (hid, 2 * c.dxf.radius, dia)
    worst = max(worst, abs(c.dxf.center.x - x), abs(c.dxf.center.y - y))
    circles.remove(c)
layers = sorted({l.dxf.name for l in doc.layers} - {'0', 'SHEET', 'Defpoints'})
assert layers == sorted({h[3] for h in holes}), layers
print('ok %d circles, worst %.6f mm' % (len(holes), worst))
PYEOF
		grep -q '^ok' "$T/dxf.out" || fail "ezdxf: $(tail -3 "$T/dxf.out")"
	fi
	end

	begin "excellon_tracespace_$tag"
	if [ ! -f "$TP/node_modules/@tracespace/parser/package.json" ]; then
		fail "@tracespace/parser is not installed in $TP (run make test-tools)"
	else
		for units in mm in; do
			run export "$design" --units "$units" -o "$T/$tag-$units.drl"
			expect_status 0
			run export "$design" --format csv -o "$T/$tag.csv"
			expect_status 0
			TP=$TP node - "$T/$tag-$units.drl" "$T/$tag.csv" "$units" > "$T/drl.out" 2>&1 <<'JSEOF'
const {createParser} = require(process.env.TP + '/node_modules/@tracespace/parser');
const fs = require('fs');
const [file, csv, units] = process.argv.slice(2);
const p = createParser();
p.feed(fs.readFileSync(file, 'utf8'));
const tree = p.results();
const fail = m => { console.log('FAIL ' + m); process.exit(1); };
if (tree.filetype !== 'drill' || !tree.done) fail('not a complete drill file');
const u = tree.children.find(c => c.type === 'units');
if (!u || u.units !== units) fail('units ' + (u && u.units));
const scale = units === 'in' ? 25.4 : 1;
const tools = {};
let tool = null;
const hits = [];
for (const c of tree.children) {
  if (c.type === 'toolDefinition') tools[c.code] = c.shape.diameter * scale;
  else if (c.type === 'toolChange') tool = c.code;
  else if (c.type === 'graphic') hits.push({x: Number(c.coordinates.x) * scale, y: Number(c.coordinates.y) * scale, d: tools[tool]});
}
const rows = fs.readFileSync(csv, 'utf8').trim().split('\n').slice(1).map(l => l.split(','));
if (hits.length !== rows.length) fail(hits.length + ' hits for ' + rows.length + ' holes');
const tol = units === 'in' ? 0.0003 : 0.0001;
for (const r of rows) {
  const x = Number(r[2]), y = Number(r[3]), d = Number(r[7]);
  const k = hits.findIndex(h => Math.abs(h.x - x) <= tol && Math.abs(h.y - y) <= tol);
  if (k < 0) fail('hole ' + r[1] + ' at ' + x + ',' + y + ' not drilled');
  if (Math.abs(hits[k].d - d) > tol) fail('hole ' + r[1] + ' drilled with ' + hits[k].d + ' mm, not ' + d);
  hits.splice(k, 1);
}
const distinct = new Set(rows.map(r => r[6])).size;
if (Object.keys(tools).length !== distinct) fail(Object.keys(tools).length + ' tools for ' + distinct + ' drills');
console.log('ok ' + rows.length + ' holes, ' + distinct + ' tools');
JSEOF
			grep -q '^ok' "$T/drl.out" || fail "tracespace ($units): $(tail -3 "$T/drl.out")"
		done
	fi
	end

	begin "excellon_gerbv_$tag"
	if ! command -v gerbv > /dev/null 2>&1; then
		fail "gerbv is not installed (run make test-tools)"
	else
		run export "$design" -o "$T/$tag.drl"
		# gerbv re-exports what it read, in inches to 0.0001 in (2.54 um)
		HOME=$T timeout 60 gerbv -x drill -o "$T/$tag-gerbv.drl" "$T/$tag.drl" > "$T/gerbv.err" 2>&1 \
			|| fail "gerbv failed: $(head -3 "$T/gerbv.err")"
		! grep -q 'CRITICAL' "$T/gerbv.err" || fail "gerbv: $(grep CRITICAL "$T/gerbv.err" | head -2)"
		n=$(grep -c '^X' "$T/$tag-gerbv.drl")
		want=$(grep -c '<hole ' "$design")
		[ "$n" -eq "$want" ] || fail "gerbv read $n holes of $want"
		tools=$(grep -c '^T[0-9]*C' "$T/$tag-gerbv.drl")
		[ "$tools" -eq "$(grep -c '^T[0-9]*C' "$T/$tag.drl")" ] || fail "gerbv read $tools tools"
		# every hole of the CSV among gerbv's, to its 0.0001 in
		awk -F, 'NR > 1 { print $5, $6 }' "$T/$tag.csv" > "$T/want.xy"
		sed -n 's/^X\(-\{0,1\}[0-9]*\)Y\(-\{0,1\}[0-9]*\)$/\1 \2/p' "$T/$tag-gerbv.drl" > "$T/got.xy"
		awk 'NR == FNR { gx[NR] = $1 / 10000; gy[NR] = $2 / 10000; n = NR; next }
		     { ok = 0; for (i = 1; i <= n; i++) { dx = gx[i] - $1; dy = gy[i] - $2;
		       if (dx < 0) dx = -dx; if (dy < 0) dy = -dy; if (dx <= 0.00006 && dy <= 0.00006) ok = 1 }
		       if (!ok) { print "missing " $0; bad = 1 } }
		     END { exit bad }' "$T/got.xy" "$T/want.xy" > "$T/gerbv.cmp" ||
			fail "gerbv: $(head -2 "$T/gerbv.cmp")"
	fi
	end

	begin "svg_inkscape_and_plenum_$tag"
	run export "$design" -o "$T/$tag.svg"
	expect_status 0
	[ "$(grep -c '<circle id="hole-' "$T/$tag.svg")" -eq "$(grep -c '<hole ' "$design")" ] ||
		fail "not one circle per hole"
	# plenum reads it back as the same design
	run convert "$T/$tag.svg" -o "$T/$tag-back.xml"
	expect_status 0
	run convert "$design" -o "$T/$tag-src.xml"
	cmp -s "$T/$tag-back.xml" "$T/$tag-src.xml" || fail "read back as another design: $(diff "$T/$tag-back.xml" "$T/$tag-src.xml" | head -4)"
	[ ! -s "$T/err" ] || fail "warnings reading it back: $(head -2 "$T/err")"
	# one Inkscape layer per drill
	layers=$(grep -c 'inkscape:groupmode="layer" id="layer-DRILL' "$T/$tag.svg")
	[ "$layers" -eq "$(sed -n 's/.*drill="\([^"]*\)".*/\1/p' "$design" | sort -u | wc -l)" ] ||
		fail "$layers drill layers"
	if ! command -v inkscape > /dev/null 2>&1; then
		fail "inkscape is not installed (run make test-tools)"
	else
		HOME=$T timeout 120 inkscape --query-all "$T/$tag.svg" > "$T/query.txt" 2> "$T/ink.err" ||
			fail "inkscape --query-all failed: $(tail -2 "$T/ink.err")"
		# each circle's visual box (px at 96/in, the 0.1 mm stroke included)
		# is centred on its hole, the sheet rectangle's centre the origin
		awk -F, 'NR == FNR { x[$2] = $3; y[$2] = $4; d[$2] = $8; next }
		         $1 == "sheet" { cx = ($2 + $4 / 2) * 25.4 / 96; cy = ($3 + $5 / 2) * 25.4 / 96; next }
		         $1 ~ /^hole-/ { id = substr($1, 6); n++
		           ex = ($2 + $4 / 2) * 25.4 / 96 - cx - x[id]; ey = cy - ($3 + $5 / 2) * 25.4 / 96 - y[id]
		           ed = $4 * 25.4 / 96 - 0.1 - d[id]
		           if (ex < 0) ex = -ex; if (ey < 0) ey = -ey; if (ed < 0) ed = -ed
		           if (!(id in x) || ex > 0.002 || ey > 0.002 || ed > 0.002) { print "hole " id ": off by " ex ", " ey ", " ed; bad = 1 } }
		         END { print n " circles"; exit bad }' "$T/$tag.csv" "$T/query.txt" > "$T/ink.cmp" 2>&1 ||
			fail "inkscape: $(head -2 "$T/ink.cmp")"
		grep -q "^$(grep -c '<hole ' "$design") circles$" "$T/ink.cmp" || fail "inkscape found $(tail -1 "$T/ink.cmp")"
	fi
	end
done

begin csv_columns
run export "$D" -o "$T/d.csv"
expect_status 0
head -1 "$T/d.csv" | grep -qx 'number,id,x_mm,y_mm,x_in,y_in,drill,diameter_mm,diameter_in' || fail "header: $(head -1 "$T/d.csv")"
[ "$(awk -F, 'NR > 1' "$T/d.csv" | wc -l)" -eq 20 ] || fail "not 20 rows"
# numbers 1..20 in order, mm and in agree, each id once
awk -F, 'NR > 1 { if ($1 != NR - 1) bad = "number " $1 " on row " NR
                  dx = $3 / 25.4 - $5; if (dx < 0) dx = -dx; if (dx > 0.00001) bad = "x in/mm " $0
                  if (seen[$2]++) bad = "id " $2 " twice" }
         END { if (bad) { print bad; exit 1 } }' "$T/d.csv" || fail "rows: $(awk -F, 'NR > 1 && $1 != NR - 1' "$T/d.csv" | head -1)"
# the numbers are the template's: hole 12 is the first drilled (#40, from the centre)
sed -n 2p "$T/d.csv" | grep -q '^1,12,14.5633,-10.4447,0.57336,-0.41121,#40,2.4892,0.0980$' || fail "row 1: $(sed -n 2p "$T/d.csv")"
# --origin corner shifts by half the sheet, never mirrors
run export "$D" --origin corner -o "$T/c.csv"
expect_status 0
sed -n 2p "$T/c.csv" | grep -q '^1,12,128.8633,103.8553,' || fail "corner: $(sed -n 2p "$T/c.csv")"
run export "$D" --origin -4.5in,-4.5in -o "$T/c2.csv"
cmp -s "$T/c.csv" "$T/c2.csv" || fail "--origin -4.5in,-4.5in differs from corner"
# the same bytes every time
run export "$D" -o "$T/d2.csv"
cmp -s "$T/d.csv" "$T/d2.csv" || fail "not deterministic"
run export "$D" --format dxf -o -
expect_status 0
head -c 200 "$T/out" | grep -q 'SECTION' || fail "-o - wrote no DXF"
end

begin export_refusals
echo keep > "$T/keep.dxf"
run export "$ROOT/tests/data/design-same-place.xml" -o "$T/keep.dxf"
expect_status 1
expect_err "nothing exported"
grep -qx keep "$T/keep.dxf" || fail "an invalid design overwrote the output"
run export "$D" -o "$T/x.pdf"
expect_status 2
expect_no_file "$T/x.pdf"
run export "$D" -o -
expect_status 2
run export "$D" --units in -o "$T/x.dxf"
expect_status 2
expect_no_file "$T/x.dxf"
run export "$D" --format gerber -o "$T/x.dxf"
expect_status 2
run export "$D" --origin 1e308m,0m -o "$T/x.dxf"
expect_no_crash
[ "$status" -ne 0 ] || fail "an absurd origin was taken"
expect_no_file "$T/x.dxf"
run export "$ROOT/tests/data/design-truncated.xml" -o "$T/x.dxf"
expect_status 1
expect_no_file "$T/x.dxf"# a design named by a file name that holds a line break and a command
evil="$T/evil
M30.tsv"
"$PLENUM" convert "$D" -o "$evil" 2> /dev/null
run export "$evil" -o "$T/evil.drl"
expect_status 0
[ "$(grep -c '^M30$' "$T/evil.drl")" -eq 1 ] && [ "$(tail -1 "$T/evil.drl")" = M30 ] ||
	fail "the design's name broke out of its comment: $(grep -n M30 "$T/evil.drl" | head -2)"
end
