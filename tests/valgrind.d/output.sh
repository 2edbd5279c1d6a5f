# tests/valgrind.sh's extra for each design $d (named $n): the output
# module's other paths, a link followed to its target, a FIFO with a
# reader, a full device (exit 1) and standard output to /dev/full.
rm -f "$tmp/real.ngc" "$tmp/link.ngc" "$tmp/fifo.ngc"
ln -s real.ngc "$tmp/link.ngc"
vgrun "output-link/$n" gcode "$d" --tool-length same -o "$tmp/link.ngc"
mkfifo "$tmp/fifo.ngc"
timeout 120 cat "$tmp/fifo.ngc" > /dev/null &
vgrun "output-fifo/$n" gcode "$d" --tool-length same -o "$tmp/fifo.ngc"
wait
rm -f "$tmp/full"
if mknod "$tmp/full" c 1 7 2>/dev/null; then
	vgrun "output-full-device/$n" gcode "$d" --tool-length same -o "$tmp/full"
fi
$vg "$plenum" check "$d" > /dev/full 2> "$tmp/err"
if [ $? -eq 99 ]; then
	echo "FAIL valgrind/output-stdout-full/$n"
	head -n 30 "$tmp/err" | sed 's/^/#   /'
else
	echo "PASS valgrind/output-stdout-full/$n"
fi
