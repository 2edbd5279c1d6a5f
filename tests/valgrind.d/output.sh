# tests/valgrind.sh's extra for each design $d (named $n): the output
# module's other paths, a link followed to its target, a FIFO with a
# reader, /dev/full (exit 1) and standard output to /dev/full.
rm -f "$tmp/real.ngc" "$tmp/link.ngc" "$tmp/fifo.ngc"
ln -s real.ngc "$tmp/link.ngc"
vgrun "output-link/$n" gcode "$d" -o "$tmp/link.ngc"
mkfifo "$tmp/fifo.ngc"
timeout 120 cat "$tmp/fifo.ngc" > /dev/null &
vgrun "output-fifo/$n" gcode "$d" -o "$tmp/fifo.ngc"
wait
vgrun "output-dev-full/$n" gcode "$d" -o /dev/full
$vg "$plenum" check "$d" > /dev/full 2> "$tmp/err"
if [ $? -eq 99 ]; then
	echo "FAIL valgrind/output-stdout-full/$n"
	head -n 30 "$tmp/err" | sed 's/^/#   /'
else
	echo "PASS valgrind/output-stdout-full/$n"
fi
