# tests/valgrind.d/template.sh: sourced by tests/valgrind.sh for each design
# $d (named $n): `plenum template` as a tiled letter PDF, a one-page SVG and
# a small PNG (--patch-only and --force run under ASan in the e2e tests).
vgrun "template-pdf/$n" template "$d" -o "$tmp/t.pdf"
vgrun "template-svg/$n" template "$d" --pressure 100Pa -o "$tmp/t.svg"
vgrun "template-png/$n" template "$d" --pressure 100Pa -o "$tmp/t.png" --dpi 20
