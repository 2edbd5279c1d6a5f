#!/bin/sh
# tests/e2e/test_template.sh: `plenum template` end to end (issue 5).  The
# PDF's page sizes through pdfinfo; its pages rasterised by pdftoppm at
# 600 dpi, the SVG by rsvg-convert and the PNG as written, then measured by
# tests/template/pixcheck.c: every hole's circle at its design position and
# diameter within 0.1 mm (sampled along the ring and just inside and outside
# it), each hole on exactly one page, the rulers 100 mm and 4 in within
# 0.1 mm, the registration marks of neighbouring tiles coinciding within
# 0.1 mm when the tiles are laid over each other, every tile's horizontal
# and vertical rulers in mm and inches.  The words' boxes that poppler reads
# from the PDF (pdftotext -bbox) checked by tests/template/labelcheck.c
# against each other and against the marks the design places: no label
# over a mark or another label, for every design and a 60-hole layout.
# The key's symbols named as drawn, an optimised design titled with its own
# name and date.  Then reproducible bytes, /PrintScaling /None under qpdf
# --check, the SVG's sizes and embedded design, the PNG's pHYs, refusals
# and `make templates`' script.
. "$(dirname "$0")/lib.sh"

D=$ROOT/designs
PIX=$T/pixcheck
LAB=$T/labelcheck

# The checkers are built against the plain library whatever build is
# tested, with the libraries the Makefile names.
pkgs=$(sed -n 's/^PKGS *= *//p' "$ROOT/Makefile")
for c in pixcheck labelcheck; do
	cc -std=c11 -D_POSIX_C_SOURCE=200809L -D_DEFAULT_SOURCE -O2 -I"$ROOT/include" \
		"$ROOT/tests/template/$c.c" "$ROOT/build/libplenum.a" \
		$(pkg-config --cflags --libs $pkgs) -lm -pthread \
		-o "$T/$c" 2> "$T/cc.err" || { echo "#   $c does not build: $(head -c 400 "$T/cc.err")"; }
done

# pix NAME ARGS...: runs the checker; its report goes to $T/NAME.pix.
pix() {
	name=$1
	shift
	if [ ! -x "$PIX" ]; then
		fail "no pixcheck"
		return
	fi
	"$PIX" "$@" > "$T/$name.pix" 2>&1 || fail "pixcheck: $(grep -m 3 FAIL "$T/$name.pix" | tr '\n' ' ')"
	sed -n 's/^\(holes\|rulers\|ruler\) /#   '"$name"': \1 /p' "$T/$name.pix"
}

# labels NAME PDF CHECKER-ARGS...: the PDF's words (pdftotext -bbox) against
# each other and the marks; the report goes to $T/NAME.lab.
labels() {
	name=$1
	pdf=$2
	shift 2
	if [ ! -x "$LAB" ]; then
		fail "no labelcheck"
		return
	fi
	pdftotext -bbox "$pdf" "$T/$name.html" || { fail "pdftotext -bbox failed on $pdf"; return; }
	"$LAB" "$@" "$T/$name.html" > "$T/$name.lab" 2>&1 ||
		fail "labelcheck $name: $(grep -m 3 FAIL "$T/$name.lab" | tr '\n' ' ')"
	grep -q "^labels " "$T/$name.lab" || fail "labelcheck $name: $(head -c 300 "$T/$name.lab")"
	sed -n 's/^\(labels\|nearest\) /#   '"$name"': \1 /p' "$T/$name.lab"
}

# tile_captions PDF: for every tile page (its header says "(row R of N"),
# how many ruler captions "mm" and "in" it carries, as "PAGE MM IN" lines.
tile_captions() {
	pdftotext -bbox "$1" - 2> /dev/null | awk '
		/<page / { p++ }
		/>\(row</ { tile[p] = 1 }
		/>mm<\/word>/ { mm[p]++ }
		/>in<\/word>/ { inch[p]++ }
		END { for (k = 1; k <= p; k++) if (tile[k]) print k, mm[k] + 0, inch[k] + 0 }'
}

# pages PDF: the number of pages pdfinfo counts.
pages() { pdfinfo "$1" 2> /dev/null | sed -n 's/^Pages: *//p'; }

# sizes PDF: every page's size as "W x H" in points, one a line.
sizes() {
	n=$(pages "$1")
	pdfinfo -f 1 -l "${n:-1}" "$1" 2> /dev/null | sed -n 's/^Page *[0-9]* size: *\([0-9.]* x [0-9.]*\) pts.*/\1/p'
}

# raster PDF PREFIX DPI: the pages as PREFIX-N.pgm, in order.
raster() {
	rm -f "$2"-*.pgm
	pdftoppm -r "$3" -gray "$1" "$2" || fail "pdftoppm failed on $1"
	ls "$2"-*.pgm 2> /dev/null | sort -t- -k2 -n
}

begin template_help
run template --help
expect_status 0
expect_out "usage: plenum template DESIGN -o OUT.pdf|OUT.svg|OUT.png"
expect_out "--paper P"
expect_out "--patch-only"
expect_out "--dpi N"
expect_out "--force"
expect_out "--margin LEN"
end

begin template_usage_errors
run template "$D/default.xml"
expect_status 2
expect_err "no output"
run template "$D/default.xml" -o "$T/u.pdf" --paper b5
expect_status 2
expect_err "unknown paper 'b5'"
run template "$D/default.xml" -o "$T/u.pdf" --paper 100x200
expect_status 2
run template "$D/default.xml" -o "$T/u.txt"
expect_status 2
expect_err ".pdf, .svg or .png"
run template "$D/default.xml" -o "$T/u.pdf" --dpi 300
expect_status 2
expect_err "--dpi applies to PNG output only"
run template "$D/default.xml" -o "$T/u.png" --dpi 5
expect_status 2
run template "$D/default.xml" -o "$T/u.png" --dpi 4801
expect_status 2
run template -o "$T/u.pdf"
expect_status 2
expect_err "no design given"
run template "$D/default.xml" "$D/small.xml" -o "$T/u.pdf"
expect_status 2
run template "$D/default.xml" -o "$T/u.pdf" --bogus
expect_status 2
for f in u.pdf u.txt u.png; do expect_no_file "$T/$f"; done
end

begin template_bad_input
run template "$T/missing.xml" -o "$T/b.pdf"
expect_status 1
expect_no_file "$T/b.pdf"
SOURCE_DATE_EPOCH=yesterday "$PLENUM" template "$D/small.xml" -o "$T/b.pdf" > "$T/out" 2> "$T/err"
status=$?
expect_status 1
expect_err "SOURCE_DATE_EPOCH"
expect_no_file "$T/b.pdf"
run template "$D/paper-simulation.xml" -o "$T/b.pdf" --patch-only
expect_status 1
expect_err "does not fit on letter"
expect_no_file "$T/b.pdf"
end

cat > "$T/bad.xml" << 'EOF'
<?xml version="1.0" encoding="UTF-8"?>
<design xmlns="urn:plenum:design:1" name="bad">
  <sheet width="9in" height="9in" thickness="0.125in" material="acrylic"/>
  <array shape="rectangle" width="4in" height="4in" min-spacing="0.4in" drills="#40-#25"/>
  <holes>
    <hole id="1" x="0in" y="0in" drill="#40"/>
    <hole id="2" x="0.2in" y="0in" drill="#36"/>
    <hole id="3" x="1in" y="1in" drill="#10"/>
    <hole id="4" x="-1in" y="0in" drill="#28"/>
  </holes>
</design>
EOF

begin template_invalid_refused
echo old > "$T/inv.pdf"
run template "$T/bad.xml" -o "$T/inv.pdf"
expect_status 1
expect_err "bad.xml: hole 3 (#10) is outside the design's drills #40-#25 (nearest #25): drills= in the design, or --drills, widens the range"
[ "$(cat "$T/inv.pdf")" = old ] || fail "a refused design changed the output file"
# with every drill allowed, the spacing is what is wrong
sed 's/drills="#40-#25"/drills="#40-#10"/' "$T/bad.xml" > "$T/bad2.xml"
run template "$T/bad2.xml" -o "$T/inv.pdf"
expect_status 1
expect_err "holes 1 and 2 are 0.200 in"
expect_err "design 'bad' is invalid: holes 1 and 2"
expect_err "not a valid design: \`plenum check $T/bad2.xml\` lists every problem; --force"
[ "$(cat "$T/inv.pdf")" = old ] || fail "a refused design changed the output file"
run template "$T/bad.xml" -o "$T/inv.png" --force --paper tabloid --dpi 100
expect_status 0
expect_err "warning: drawing an invalid design: 2 problems marked in red"
expect_file "$T/inv.png"
end

begin template_pdf_tabloid
run template "$D/default.xml" -o "$T/tab.pdf" --paper tabloid
expect_status 0
[ "$(pages "$T/tab.pdf")" = 1 ] || fail "tabloid: $(pages "$T/tab.pdf") pages, expected 1"
[ "$(sizes "$T/tab.pdf")" = "792 x 1224" ] || fail "tabloid page size '$(sizes "$T/tab.pdf")'"
pdfinfo "$T/tab.pdf" > "$T/info"
grep -q "^Title: *default: drilling template" "$T/info" || fail "no title: $(head -n 3 "$T/info")"
grep -q "^Creator: *plenum " "$T/info" || fail "no creator"
grep -q "^CreationDate: *Mon Dec 14 00:00:00 2026" "$T/info" || fail "creation date: $(grep CreationDate "$T/info")"
pix tabloid --paper tabloid --dpi 600 "$D/default.xml" $(raster "$T/tab.pdf" "$T/tab" 600)
pdftotext "$T/tab.pdf" "$T/tab.txt"
grep -q "Print at 100 % (Actual size). Measure both rulers before drilling." "$T/tab.txt" \
	|| fail "no print line"
grep -q "Seen from the drilled (top) side" "$T/tab.txt" || fail "no side seen"
grep -q "20 holes with 11 drills" "$T/tab.txt" || fail "no hole count"
grep -q "Date 2026-12-14" "$T/tab.txt" || fail "no date"
end

begin template_title_j
# J from where the design came from, when it records it
sed 's|<holes>|<provenance algorithm="cobyla" version="0.1.0" seed="42" evaluations="300" j-in-sample="0.61234" j-held-out="0.58765" releases="16" duration="60s"/>\n  <holes>|' \
	"$D/small.xml" > "$T/prov.xml"
run template "$T/prov.xml" -o "$T/prov.pdf" --paper tabloid
expect_status 0
pdftotext "$T/prov.pdf" - > "$T/prov.txt"
grep -q "^J 0.5877 held out, 0.6123 in the search$" "$T/prov.txt" \
	|| fail "no J in the title block: $(grep -m 1 J "$T/prov.txt")"
grep -q "^Optimised by cobyla: seed 42, 300 evaluations of 16 releases x 60 s$" "$T/prov.txt" \
	|| fail "no search in the title block: $(grep -m 1 Optimised "$T/prov.txt")"
pdftotext "$T/tab.pdf" - | grep -q "^J " && fail "J on a design that records none"
end

begin template_pdf_a3_small
run template "$D/small.xml" -o "$T/a3.pdf" --paper a3
expect_status 0
[ "$(sizes "$T/a3.pdf")" = "841.89 x 1190.55" ] || fail "a3 page size '$(sizes "$T/a3.pdf")'"
pix a3 --paper a3 --dpi 600 "$D/small.xml" $(raster "$T/a3.pdf" "$T/a3" 600)
end

begin template_pdf_letter_tiles
run template "$D/default.xml" -o "$T/let.pdf"
expect_status 0
[ "$(pages "$T/let.pdf")" = 3 ] || fail "letter: $(pages "$T/let.pdf") pages, expected the key and 2 tiles"
[ "$(sizes "$T/let.pdf" | sort -u)" = "612 x 792" ] || fail "letter sizes: $(sizes "$T/let.pdf" | tr '\n' ' ')"
pix letter --dpi 600 "$D/default.xml" $(raster "$T/let.pdf" "$T/let" 600)
grep -q "tile pairs 1 laid over" "$T/letter.pix" || fail "the two tiles were not laid over each other"
pdftotext "$T/let.pdf" "$T/let.txt"
grep -q "Tile A1 (row 1 of 1, column 1 of 2)" "$T/let.txt" || fail "no tile label"
grep -q "Tile A2" "$T/let.txt" || fail "no second tile label"
# every tile: a horizontal and a vertical ruler, each of 100 mm and 4 in,
# measured on the raster (pixcheck), and their captions in the text
rulers=$(sed -n 's/^rulers \([0-9]*\) checked.*/\1/p' "$T/letter.pix")
[ "${rulers:-0}" -eq $((4 + 4 * 2)) ] || fail "$rulers rulers measured on the key and 2 tiles, expected 12"
tile_captions "$T/let.pdf" > "$T/let.cap"
[ "$(wc -l < "$T/let.cap")" -eq 2 ] || fail "captions found on $(wc -l < "$T/let.cap") tiles, expected 2"
while read -r pg mm inch; do
	[ "$mm" -eq 2 ] && [ "$inch" -eq 2 ] || fail "page $pg: $mm mm and $inch in ruler captions, expected 2 and 2"
done < "$T/let.cap"
end

begin template_margin_and_tile_rulers
# a printer that cannot print within 20 mm of the edge: nothing is drawn
# there (pixcheck looks at every page within its margin, 8 mm by default),
# every tile still carries its 10 cm and 4 in ruler, all measured
run template "$D/default.xml" -o "$T/m20.pdf" --margin 20mm
expect_status 0
n=$(pages "$T/m20.pdf")
[ "${n:-0}" -ge 3 ] || fail "--margin 20mm: $n pages"
pix m20 --dpi 300 --margin 20 "$D/default.xml" $(raster "$T/m20.pdf" "$T/m20" 300)
rulers=$(sed -n 's/^rulers \([0-9]*\) checked.*/\1/p' "$T/m20.pix")
[ "${rulers:-0}" -eq $((4 + 4 * (n - 1))) ] || fail "$rulers rulers measured on $n pages"
[ "$(tile_captions "$T/m20.pdf" | awk '$2 == 2 && $3 == 2' | wc -l)" -eq $((n - 1)) ] ||
	fail "not two mm and two in captions on every tile: $(tile_captions "$T/m20.pdf" | tr '\n' ' ')"
for bad in 1mm 61mm 0mm 20 -5mm nan; do
	run template "$D/default.xml" -o "$T/mbad.pdf" --margin "$bad"
	expect_status 2
	expect_no_file "$T/mbad.pdf"
done
# a margin too wide for a tile's ruler is refused, not drawn without it
run template "$D/small.xml" -o "$T/mbad.pdf" --paper 150mmx300mm --margin 22mm
expect_status 1
expect_err "too narrow for its"
expect_no_file "$T/mbad.pdf"
end

begin template_pdf_a4_legal_tiles
for p in a4 legal; do
	run template "$D/small.xml" -o "$T/$p.pdf" --paper "$p"
	expect_status 0
	pix "$p" --paper "$p" --dpi 300 "$D/small.xml" $(raster "$T/$p.pdf" "$T/$p" 300)
done
[ "$(sizes "$T/a4.pdf" | sort -u)" = "595.276 x 841.89" ] || fail "a4 sizes: $(sizes "$T/a4.pdf" | sort -u)"
[ "$(sizes "$T/legal.pdf" | sort -u)" = "612 x 1008" ] || fail "legal sizes: $(sizes "$T/legal.pdf" | sort -u)"
end

begin template_pdf_disc_tiles
# the paper's 0.5 m disc on letter: many tiles, seams between the holes
run template "$D/paper-simulation.xml" -o "$T/disc.pdf"
expect_status 0
n=$(pages "$T/disc.pdf")
[ "${n:-0}" -ge 10 ] || fail "the 0.6 m sheet took $n pages"
pix disc --dpi 300 "$D/paper-simulation.xml" $(raster "$T/disc.pdf" "$T/disc" 300)
end

# No label over a mark or another label: every design on letter (tiled),
# on tabloid (one page) and as a patch, and 60 holes in the 4 in patch.
begin template_labels_clear
for d in "$D"/*.xml; do
	n=$(basename "$d" .xml)
	for p in letter tabloid; do
		run template "$d" -o "$T/lab-$n-$p.pdf" --paper "$p"
		expect_status 0
		labels "lab-$n-$p" "$T/lab-$n-$p.pdf" --paper "$p" "$d"
	done
done
run template "$D/default.xml" -o "$T/lab-patch.pdf" --patch-only
expect_status 0
labels lab-patch "$T/lab-patch.pdf" --patch-only "$D/default.xml"
run random -n 60 --seed 1 -o "$T/r60.xml"
expect_status 0
[ "$(grep -c '<hole ' "$T/r60.xml")" -eq 60 ] || fail "the random layout has $(grep -c '<hole ' "$T/r60.xml") holes"
for p in letter tabloid; do
	run template "$T/r60.xml" -o "$T/r60-$p.pdf" --paper "$p"
	expect_status 0
	labels "r60-$p" "$T/r60-$p.pdf" --paper "$p" "$T/r60.xml"
	grep -q "^labels 60 of 60 holes found" "$T/r60-$p.lab" || fail "r60 $p: $(head -n 1 "$T/r60-$p.lab")"
done
end

# One symbol per meaning, each named on the key page as it is drawn; the
# tile marks only where there are tiles.
begin template_symbols_named
for f in let tab; do
	pdftotext "$T/$f.pdf" "$T/$f.sym" 2> /dev/null
	grep -q '^Hole: a circle of its drill.s size, a small cross, a label such as "1 #40"$' "$T/$f.sym" ||
		fail "$f: the hole's symbol is not named: $(grep -m 1 '^Hole' "$T/$f.sym")"
	grep -q "Centre-punch where the cross's lines meet; drill in number order" "$T/$f.sym" ||
		fail "$f: no punching instruction"
	grep -q "^Sheet centre: a circle with two black quarters, the G-code's x 0, y 0.$" "$T/$f.sym" ||
		fail "$f: the centre mark is not named"
	grep -q "^Not a hole: do not drill it.$" "$T/$f.sym" || fail "$f: the centre mark is not said not to be a hole"
	! grep -qi "every cross" "$T/$f.sym" || fail "$f: 'every cross' is ambiguous"
done
grep -q "^Tile mark: a cross through a square, in the dashed overlap bands.$" "$T/let.sym" ||
	fail "the tiled key does not name the tile mark"
! grep -q "^Tile mark" "$T/tab.sym" || fail "a one-page template names tile marks it has not"
end

# An optimised design is titled with its own name and the date it was
# written, SOURCE_DATE_EPOCH's, and its key says where it came from.
begin template_optimised_title
SOURCE_DATE_EPOCH=1700000000 "$PLENUM" optimise "$D/default.xml" --evals 4 --releases 2 --duration 10s \
	--seed 3 --threads 1 --quiet -o "$T/opt.xml" > "$T/out" 2> "$T/err"
status=$?
expect_status 0
grep -q '<design [^>]*name="default-optimised" date="2023-11-14"' "$T/opt.xml" ||
	fail "the optimised design: $(grep -m 1 '<design' "$T/opt.xml")"
grep -q '<provenance [^>]*base="default"' "$T/opt.xml" || fail "no base in the provenance"
run template "$T/opt.xml" -o "$T/opt.pdf"
expect_status 0
pdfinfo "$T/opt.pdf" > "$T/opt.info"
grep -q "^Title: *default-optimised: drilling template$" "$T/opt.info" || fail "$(grep Title "$T/opt.info")"
grep -q "^CreationDate: *Tue Nov 14 00:00:00 2023" "$T/opt.info" || fail "$(grep CreationDate "$T/opt.info")"
pdftotext "$T/opt.pdf" "$T/opt.txt"
grep -q "^default-optimised: drilling template at 1:1$" "$T/opt.txt" || fail "the key's title: $(head -n 1 "$T/opt.txt")"
grep -q "^Date 2023-11-14 " "$T/opt.txt" || fail "the key's date: $(grep -m 1 '^Date' "$T/opt.txt")"
grep -q "^Optimised from default by esch: seed 3, 4 evaluations of 2 releases x 10 s$" "$T/opt.txt" ||
	fail "no provenance: $(grep -m 1 '^Optimised' "$T/opt.txt")"
grep -q "^J [0-9.]* held out, [0-9.]* in the search$" "$T/opt.txt" || fail "no J on the key"
grep -q "default-optimised$" "$T/opt.txt" || fail "the tiles' headers do not name the design"
# resumed, it keeps its name and base; the date is the day it is written again
SOURCE_DATE_EPOCH=1800000000 "$PLENUM" optimise --resume "$T/opt.xml" --evals 6 --releases 2 \
	--duration 10s --threads 1 --quiet -o "$T/opt2.xml" > "$T/out" 2> "$T/err"
status=$?
expect_status 0
grep -q '<design [^>]*name="default-optimised" date="2027-01-15"' "$T/opt2.xml" ||
	fail "the resumed design: $(grep -m 1 '<design' "$T/opt2.xml")"
grep -q '<provenance [^>]*base="default"' "$T/opt2.xml" || fail "the resumed design lost its base"
SOURCE_DATE_EPOCH=soon "$PLENUM" optimise "$D/default.xml" --evals 4 --releases 2 --duration 10s \
	--quiet -o "$T/opt3.xml" > "$T/out" 2> "$T/err"
status=$?
expect_status 1
expect_err "SOURCE_DATE_EPOCH"
expect_no_file "$T/opt3.xml"
end

begin template_patch_only
run template "$D/default.xml" -o "$T/patch.pdf" --patch-only
expect_status 0
[ "$(pages "$T/patch.pdf")" = 1 ] || fail "patch: $(pages "$T/patch.pdf") pages"
pix patch --patch-only --dpi 600 "$D/default.xml" $(raster "$T/patch.pdf" "$T/patch" 600)
pdftotext "$T/patch.pdf" "$T/patch.txt"
[ "$(grep -c "sheet edge 63.50 mm (2.500 in) beyond the array" "$T/patch.txt")" -eq 4 ] \
	|| fail "the four distances to the sheet edges are missing"
grep -q "114.30 mm (4.500 in) from the centre" "$T/patch.txt" || fail "no distance from the centre"
end

begin template_pdf_valid
for f in tab let patch disc; do
	qpdf --check "$T/$f.pdf" > "$T/qpdf" 2>&1 || fail "$f: qpdf --check: $(tail -n 3 "$T/qpdf")"
	grep -q "No syntax or stream encoding errors" "$T/qpdf" || fail "$f: qpdf: $(tail -n 2 "$T/qpdf")"
	pdfinfo "$T/$f.pdf" > /dev/null 2>&1 || fail "$f: pdfinfo refuses it"
	[ "$(grep -a -c "/ViewerPreferences << /PrintScaling /None >>" "$T/$f.pdf")" -eq 1 ] \
		|| fail "$f: no /PrintScaling /None"
	# the preference is in the Catalog the last trailer names
	root=$(grep -a '/Root' "$T/$f.pdf" | tail -n 1 | awk '{print $2}')
	qpdf --show-object="$root" "$T/$f.pdf" > "$T/cat" 2>&1
	grep -q "/PrintScaling /None" "$T/cat" && grep -q "/Type /Catalog" "$T/cat" \
		|| fail "$f: the Catalog lacks the preference: $(head -c 200 "$T/cat")"
done
end

begin template_svg
run template "$D/default.xml" -o "$T/t.svg" --paper tabloid
expect_status 0
grep -q '<svg [^>]*width="279.4mm" height="431.8mm" viewBox="0 0 279.4 431.8"' "$T/t.svg" \
	|| fail "root: $(grep -m 1 '<svg' "$T/t.svg" | head -c 300)"
grep -q '<metadata>' "$T/t.svg" && grep -q '<design xmlns="urn:plenum:design:1" name="default"' "$T/t.svg" \
	|| fail "no design in <metadata>"
! grep -q '<use' "$T/t.svg" || fail "the SVG clones elements"
rsvg-convert -d 600 -p 600 -f png -o "$T/t-svg.png" "$T/t.svg" || fail "rsvg-convert failed"
pix svg --format svg --paper tabloid --dpi 600 "$D/default.xml" "$T/t-svg.png"
# letter cannot hold the sheet: one page sized to it, sheet still centred
run template "$D/small.xml" -o "$T/s.svg"
expect_status 0
rsvg-convert -d 300 -p 300 -f png -o "$T/s-svg.png" "$T/s.svg" || fail "rsvg-convert failed"
pix svg-compact --format svg --dpi 300 "$D/small.xml" "$T/s-svg.png"
end

begin template_svg_round_trip
for d in "$D"/*.xml; do
	n=$(basename "$d" .xml)
	run convert "$d" -o "$T/$n.orig.xml"
	run template "$d" -o "$T/$n.t.svg"
	expect_status 0
	run convert "$T/$n.t.svg" -o "$T/$n.back.xml"
	expect_status 0
	cmp -s "$T/$n.orig.xml" "$T/$n.back.xml" || fail "$n: the SVG reads back as another design: $(diff "$T/$n.orig.xml" "$T/$n.back.xml" | head -n 4)"
done
end

begin template_png
run template "$D/default.xml" -o "$T/t.png" --paper tabloid
expect_status 0
# pHYs: 600 dpi is 23622 pixels per metre, the resolution pixcheck reads
pix png --format png --paper tabloid "$D/default.xml" "$T/t.png"
grep -q "ok: 0 failures" "$T/png.pix" || fail "the PNG at its own resolution"
run template "$D/small.xml" -o "$T/t150.png" --dpi 150
expect_status 0
pix png150 --format png --dpi 150 "$D/small.xml" "$T/t150.png"
end

begin template_deterministic
for f in pdf svg png; do
	extra=""
	[ $f = png ] && extra="--dpi 100"
	run template "$D/default.xml" -o "$T/r1.$f" $extra
	run template "$D/default.xml" -o "$T/r2.$f" $extra
	cmp -s "$T/r1.$f" "$T/r2.$f" || fail "two $f runs differ"
done
# an undated design takes SOURCE_DATE_EPOCH, or goes without a date
SOURCE_DATE_EPOCH=1700000000 "$PLENUM" template "$T/bad.xml" --force -o "$T/e1.pdf" 2> /dev/null
SOURCE_DATE_EPOCH=1700000000 "$PLENUM" template "$T/bad.xml" --force -o "$T/e2.pdf" 2> /dev/null
cmp -s "$T/e1.pdf" "$T/e2.pdf" || fail "two runs with SOURCE_DATE_EPOCH differ"
pdfinfo "$T/e1.pdf" | grep -q "CreationDate: *Tue Nov 14 22:13:20 2023" || fail "SOURCE_DATE_EPOCH not used: $(pdfinfo "$T/e1.pdf" | grep Creation)"
pdftotext "$T/e1.pdf" - | grep -q "Date 2023-11-14" || fail "the title block lacks the date"
"$PLENUM" template "$T/bad.xml" --force -o "$T/e3.pdf" 2> /dev/null
! pdfinfo "$T/e3.pdf" | grep -q CreationDate || fail "a creation date from nowhere"
pdftotext "$T/e3.pdf" - | grep -q "Date not recorded" || fail "the title block should say the date is not recorded"
end

begin template_stdout
run template "$D/small.xml" -o - --format svg
expect_status 0
head -c 200 "$T/out" | grep -q "<svg" || fail "no SVG on standard output"
run template "$D/small.xml" -o -
expect_status 0
[ "$(head -c 5 "$T/out")" = "%PDF-" ] || fail "no PDF on standard output"
end

begin template_make_templates
mkdir -p "$T/designs"
cp "$D/small.xml" "$D/default.xml" "$T/designs/"
sh "$ROOT/tools/templates.sh" "$PLENUM" "$T/designs" "$T/templates" > "$T/out" 2> "$T/err"
status=$?
expect_status 0
for n in small default; do
	for e in pdf svg; do expect_file "$T/templates/$n.$e"; done
done
[ "$(pages "$T/templates/default.pdf")" = 3 ] || fail "templates/default.pdf is not the letter template"
end

# The key page prints the valve setting: evaluate's recommendation for a
# compressor behind a valve, the one given by --pressure, or a regulated
# supply's pressure.
begin "template/valve-setting"
run template "$ROOT/designs/default.xml" -o "$T/valve.pdf"
expect_status 0
pdftotext "$T/valve.pdf" - | grep -q "Valve: 90 Pa (9.2 mmH2O) above ambient, recommended; open 90 Pa" ||
	fail "no recommended setting: $(pdftotext "$T/valve.pdf" - | grep -i valve)"
pdftotext "$T/valve.pdf" - | grep -q "Clamp the sheet on a scrap backing board" || fail "no backing-board note"
run template "$ROOT/designs/small.xml" --pressure 9mmH2O -o "$T/valve2.pdf"
expect_status 0
pdftotext "$T/valve2.pdf" - | grep -q "Valve: 88 Pa (9.0 mmH2O) above ambient, as given; open 1572 Pa" ||
	fail "not the given setting: $(pdftotext "$T/valve2.pdf" - | grep -i valve)"
run template "$ROOT/designs/default-regulated.xml" -o "$T/valve3.pdf"
pdftotext "$T/valve3.pdf" - | grep -q "Valve: regulated at 1500 Pa (153.0 mmH2O) above ambient" ||
	fail "no regulated pressure"
run template "$ROOT/designs/small.xml" --pressure 9 -o "$T/valve4.pdf"
expect_status 2
expect_no_file "$T/valve4.pdf"
end
