#!/bin/sh
# tests/e2e/test_output.sh: where plenum writes (issue 17).  Every command
# writes into a FIFO, a character device and a pseudo-terminal without
# replacing them, follows a link to its target, refuses a folder, and exits
# 1 with the reason and the old file intact on a full disk, /dev/full and a
# folder it may not write in; standard output's write errors are caught.
. "$(dirname "$0")/lib.sh"

D=$ROOT/designs/small.xml
pids=""
mnt=""
cleanup() {
	for p in $pids; do kill "$p" 2>/dev/null; done
	[ -n "$mnt" ] && umount "$mnt" 2>/dev/null
	rm -rf "$T"
}
trap cleanup EXIT
cd "$T" || exit 1

# trun ARGS...: run, bounded, for targets that could block (a FIFO).
trun() {
	timeout 60 "$PLENUM" "$@" > "$T/out" 2> "$T/err" < /dev/null
	status=$?
}
# reap PID TEST PATH: waits for a reader that plenum's write ends; after a
# failed run, or one that replaced PATH (test TEST PATH fails), nothing
# wrote to the reader's end, so the reader is stopped instead.
reap() {
	{ [ "$status" -eq 0 ] && test "$2" "$3"; } || kill "$1" 2>/dev/null
	wait "$1" 2>/dev/null
}

# Device nodes of the test's own where it may make them (root), so that a
# regression replaces those and never the system's; the few checks on
# /dev/full and /dev/stdout themselves put them back if they were replaced.
FULL=""
mknod "$T/full-dev" c 1 7 2>/dev/null && FULL=$T/full-dev
guard_system_nodes() {
	if [ ! -c /dev/full ]; then
		rm -f /dev/full && mknod -m 666 /dev/full c 1 7
		fail "/dev/full was replaced (it has been made again)"
	fi
	if [ ! -L /dev/stdout ]; then
		rm -f /dev/stdout && ln -s /proc/self/fd/1 /dev/stdout
		fail "/dev/stdout was replaced (it has been made again)"
	fi
}

# A frame for track: a 4 x 4 px blob on a dark 64 x 48 background.
awk 'BEGIN { print "P2"; print 64, 48; print 255
	for (y = 0; y < 48; y++) { l = ""
		for (x = 0; x < 64; x++) l = l ((x >= 30 && x <= 33 && y >= 20 && y <= 23) ? 250 : 10) " "
		print l } }' > frame.pgm

# cmd_args NAME OUT: the arguments of one command writing to OUT.
cmd_args() {
	case $1 in
	random) echo "random -n 5 --seed 3 -o $2" ;;
	convert) echo "convert $D -o $2 --format tsv" ;;
	simulate) echo "simulate $D --duration 2s --sample 10ms -o $2 --format tsv" ;;
	template) echo "template $D -o $2 --format svg" ;;
	gcode) echo "gcode $D --tool-length same -o $2" ;;
	optimise) echo "optimise $D --evals 3 --releases 2 --duration 10s --threads 1 --quiet -o $2" ;;
	report) echo "report $D --duration 10s --long 100s --releases 2 -o $2" ;;
	track) echo "track frame.pgm --rest 32,24 -o $2" ;;
	esac
}
ext() {
	case $1 in
	random | optimise) echo xml ;; convert | simulate) echo tsv ;; template) echo svg ;;
	gcode) echo ngc ;; report) echo pdf ;; track) echo csv ;;
	esac
}
COMMANDS="random convert simulate template gcode optimise report track"

# The reference output of each command, written to a regular file.
for c in $COMMANDS; do
	run $(cmd_args $c "ref.$c.$(ext $c)")
	[ "$status" -eq 0 ] && [ -s "ref.$c.$(ext $c)" ] || echo "# reference run of $c failed: $(head -c 300 "$T/err")"
done

for c in $COMMANDS; do
	e=$(ext $c)
	begin "fifo_with_reader_gets_every_byte/$c"
	rm -f "fifo.$e" got
	mkfifo "fifo.$e"
	timeout 60 cat "fifo.$e" > got &
	reader=$!
	trun $(cmd_args $c "fifo.$e")
	reap "$reader" -p "fifo.$e"
	expect_status 0
	expect_no_crash
	test -p "fifo.$e" || fail "fifo.$e is no longer a FIFO"
	cmp -s got "ref.$c.$e" || fail "the reader got $(wc -c < got) bytes, not the $(wc -c < "ref.$c.$e") of the file output"
	[ -z "$(ls -A | grep "^\.fifo\.$e\.")" ] || fail "a temporary file was left beside the FIFO"
	end

	begin "character_device_written_in_place/$c"
	rm -f "null.$e"
	if mknod "null.$e" c 1 3 2>/dev/null; then
		run $(cmd_args $c "null.$e")
		expect_status 0
		test -c "null.$e" || fail "null.$e is no longer a character device"
		[ -s "null.$e" ] && fail "null.$e holds data: it was replaced by a file"
	else
		echo "# skipped: mknod refused (the FIFO and the pty stand for devices)"
	fi
	end

	# Through a link, so that the name carries the extension that the
	# commands read the format from.
	begin "full_device_exit_1_and_survives/$c"
	if [ -n "$FULL" ]; then
		rm -f "full.$e"
		ln -s "$FULL" "full.$e"
		run $(cmd_args $c "full.$e")
		expect_status 1
		expect_err "plenum: full.$e (a link to $FULL): write error: No space left on device"
		expect_no_crash
		test -L "full.$e" || fail "the link full.$e was replaced"
		test -c "$FULL" || fail "$FULL is no longer a character device"
	else
		echo "# skipped: mknod refused; /dev/full is checked below"
	fi
	end
done

begin dev_full_named_directly
for c in convert simulate template gcode; do
	run $(cmd_args $c /dev/full)
	expect_status 1
	expect_err "plenum: /dev/full: write error: No space left on device"
	guard_system_nodes
done
end

# A job of one program per drill goes to files named after -o, never to a
# device or a FIFO, which take one program: refused before anything is
# written, and the FIFO stays a FIFO.
begin split_job_refused_on_a_fifo
rm -f split.fifo
mkfifo split.fifo
run gcode "$D" -o split.fifo
expect_status 2
expect_err "programs, one per tool, cannot go to split.fifo"
test -p split.fifo || fail "split.fifo is no longer a FIFO"
ls split.fifo-* split-*.ngc > /dev/null 2>&1 && fail "a split program was written beside the FIFO"
end

begin fifo_reader_leaving_early_is_an_error
rm -f early.tsv
mkfifo early.tsv
timeout 60 head -c 100 early.tsv > got &
reader=$!
trun simulate "$D" --duration 60s --sample 1ms -o early.tsv --format tsv
wait "$reader"
expect_status 1
expect_err "early.tsv: write error: the reader closed it after"
expect_no_crash
test -p early.tsv || fail "early.tsv is no longer a FIFO"
[ "$(wc -c < got)" -eq 100 ] || fail "the reader got $(wc -c < got) bytes"
end

begin pty_pair_gets_the_program
if command -v socat >/dev/null 2>&1; then
	socat pty,raw,echo=0,link="$T/ttyA" pty,raw,echo=0,link="$T/ttyB" 2>/dev/null &
	sp=$!
	pids="$pids $sp"
	i=0
	while { [ ! -e ttyA ] || [ ! -e ttyB ]; } && [ $i -lt 50 ]; do sleep 0.1; i=$((i + 1)); done
	n=$(wc -c < ref.gcode.ngc)
	timeout 30 head -c "$n" ttyB > got &
	reader=$!
	sleep 0.2
	trun gcode "$D" --tool-length same -o ttyA
	reap "$reader" -c ttyA
	expect_status 0
	test -L ttyA || fail "the link ttyA to the pty is no longer a link"
	test -c ttyA || fail "ttyA no longer leads to a character device"
	cmp -s got ref.gcode.ngc || fail "the pty's other end got $(wc -c < got) bytes, not the $n of the program"
	kill "$sp" 2>/dev/null
	wait "$sp" 2>/dev/null
else
	echo "# skipped: socat is not installed"
fi
end

begin unix_socket_gets_the_program
if command -v socat >/dev/null 2>&1; then
	rm -f got
	timeout 30 socat -u UNIX-LISTEN:"$T/sock" OPEN:"$T/got",creat 2>/dev/null &
	sp=$!
	i=0
	while [ ! -S sock ] && [ $i -lt 50 ]; do sleep 0.1; i=$((i + 1)); done
	trun gcode "$D" --tool-length same -o sock
	wait "$sp"
	expect_status 0
	cmp -s got ref.gcode.ngc || fail "the socket's listener got $(wc -c < got 2>/dev/null) bytes"
else
	echo "# skipped: socat is not installed"
fi
end

begin link_to_file_replaces_target_keeps_link_and_mode
printf 'old\n' > real.ngc
chmod 640 real.ngc
ln -s real.ngc link.ngc
run gcode "$D" --tool-length same -o link.ngc
expect_status 0
test -L link.ngc || fail "link.ngc is no longer a link"
[ "$(readlink link.ngc)" = real.ngc ] || fail "link.ngc now points at $(readlink link.ngc)"
cmp -s real.ngc ref.gcode.ngc || fail "real.ngc was not updated"
[ "$(stat -c %a real.ngc)" = 640 ] || fail "real.ngc's mode became $(stat -c %a real.ngc)"
end

begin relative_link_in_another_folder_resolved_from_its_folder
mkdir -p sub
printf 'old\n' > real2.ngc
ln -s ../real2.ngc sub/l.ngc
run gcode "$D" --tool-length same -o sub/l.ngc
expect_status 0
test -L sub/l.ngc || fail "sub/l.ngc is no longer a link"
cmp -s real2.ngc ref.gcode.ngc || fail "real2.ngc was not updated"
[ -e sub/real2.ngc ] && fail "a file was made in the link's folder"
[ -z "$(ls -A sub | grep -v '^l\.ngc$')" ] || fail "left in sub/: $(ls -A sub)"
end

begin link_chain_and_loop
ln -s link.ngc chain.ngc
run template "$D" -o chain.ngc --format svg
expect_status 0
test -L chain.ngc && test -L link.ngc || fail "a link of the chain was replaced"
cmp -s real.ngc ref.template.svg || fail "the chain's final target was not updated"
ln -s loop2.ngc loop1.ngc
ln -s loop1.ngc loop2.ngc
run gcode "$D" --tool-length same -o loop1.ngc
expect_status 1
expect_err "loop1.ngc: more than 40 symbolic links in a row"
test -L loop1.ngc || fail "loop1.ngc was replaced"
end

begin link_to_missing_file_creates_target
ln -s made.ngc dangling.ngc
run gcode "$D" --tool-length same -o dangling.ngc
expect_status 0
test -L dangling.ngc || fail "dangling.ngc is no longer a link"
test -f made.ngc || fail "the link's target made.ngc was not created"
cmp -s made.ngc ref.gcode.ngc || fail "made.ngc does not hold the program"
ln -s nodir/x.ngc broken.ngc
run gcode "$D" --tool-length same -o broken.ngc
expect_status 1
expect_err "broken.ngc (a link to nodir/x.ngc): cannot write: the folder nodir/ does not exist"
test -L broken.ngc || fail "broken.ngc is no longer a link"
end

begin folder_refused_by_name
for c in $COMMANDS; do
	e=$(ext $c)
	mkdir -p "adir.$e"
	run $(cmd_args $c "adir.$e")
	expect_status 1
	expect_err "plenum: adir.$e: is a folder"
	test -d "adir.$e" && [ -z "$(ls -A "adir.$e")" ] || fail "adir.$e was changed"
done
ln -s adir.ngc dirlink
run gcode "$D" --tool-length same -o dirlink
expect_status 1
expect_err "dirlink (a link to adir.ngc): is a folder"
test -L dirlink || fail "dirlink was replaced"
end

begin block_device_refused
if mknod blk b 7 0 2>/dev/null; then
	run gcode "$D" --tool-length same -o blk
	expect_status 1
	expect_err "blk: is a block device"
	test -b blk || fail "blk is no longer a block device"
else
	echo "# skipped: mknod refused"
fi
end

begin replaced_file_keeps_mode_new_file_follows_umask
printf 'old\n' > kept.ngc
chmod 604 kept.ngc
run gcode "$D" --tool-length same -o kept.ngc
expect_status 0
[ "$(stat -c %a kept.ngc)" = 604 ] || fail "kept.ngc's mode became $(stat -c %a kept.ngc)"
cmp -s kept.ngc ref.gcode.ngc || fail "kept.ngc was not updated"
if [ "$(id -u)" = 0 ]; then
	printf 'old\n' > theirs.ngc
	chown nobody:nogroup theirs.ngc && chmod 664 theirs.ngc
	run gcode "$D" --tool-length same -o theirs.ngc
	expect_status 0
	[ "$(stat -c %U:%G:%a theirs.ngc)" = nobody:nogroup:664 ] ||
		fail "root's replacement of nobody's file is $(stat -c %U:%G:%a theirs.ngc)"
fi
( umask 077; "$PLENUM" gcode "$D" --tool-length same -o private.ngc 2>/dev/null )
[ "$(stat -c %a private.ngc)" = 600 ] || fail "a new file under umask 077 has mode $(stat -c %a private.ngc)"
( umask 022; "$PLENUM" gcode "$D" --tool-length same -o public.ngc 2>/dev/null )
[ "$(stat -c %a public.ngc)" = 644 ] || fail "a new file under umask 022 has mode $(stat -c %a public.ngc)"
end

begin dev_stdout_writes_at_the_shells_offset
"$PLENUM" gcode "$D" --tool-length same -o /dev/stdout > so.ngc 2>/dev/null
cmp -s so.ngc ref.gcode.ngc || fail "-o /dev/stdout into a file differs from the program"
{ echo header; "$PLENUM" gcode "$D" --tool-length same -o /dev/stdout 2>/dev/null; } > so2.ngc
{ echo header; cat ref.gcode.ngc; } > so2.expected
cmp -s so2.ngc so2.expected || fail "-o /dev/stdout replaced what the shell had written before"
"$PLENUM" gcode "$D" --tool-length same -o /dev/stdout 2>/dev/null | cat > so3.ngc
cmp -s so3.ngc ref.gcode.ngc || fail "-o /dev/stdout into a pipe differs"
"$PLENUM" gcode "$D" --tool-length same -o /dev/stdout > /dev/full 2> err
[ $? -eq 1 ] || fail "-o /dev/stdout to /dev/full did not exit 1"
grep -q "No space left on device" err || fail "no reason given: $(cat err)"
guard_system_nodes
end

begin stdout_write_errors_exit_1
for args in "evaluate $D --releases 2 --duration 10s --json" "evaluate $D --releases 2 --duration 10s" \
            "check $D" "random -n 5 -o -" "convert $D -o - --format tsv" "gcode $D --tool-length same -o -" \
            "template $D -o - --format svg" "simulate $D --duration 1s -o - --format tsv" \
            "track frame.pgm --rest 32,24 -o -" "--help" "--version" "gcode --help"; do
	"$PLENUM" $args > /dev/full 2> err < /dev/null
	rc=$?
	[ $rc -eq 1 ] || fail "plenum $args > /dev/full exited $rc"
	grep -q "^plenum: standard output: write error: No space left on device" err ||
		fail "plenum $args > /dev/full: $(head -c 200 err)"
done
end

begin stdout_to_a_pipe_and_a_file_still_work
"$PLENUM" gcode "$D" --tool-length same -o closed.ngc >&- 2>/dev/null
[ $? -eq 0 ] && cmp -s closed.ngc ref.gcode.ngc || fail "a command that prints nothing failed with standard output closed"
"$PLENUM" check "$D" > c.out 2>/dev/null
[ $? -eq 0 ] && grep -q 'valid: 5 holes' c.out || fail "check to a file: $(cat c.out)"
"$PLENUM" evaluate "$D" --releases 2 --duration 10s --json 2>/dev/null | cat > e.json
grep -q '"objective":' e.json || fail "evaluate --json to a pipe: $(head -c 200 e.json)"
end

# A full file system: a 64 KiB tmpfs filled up, else the same checks ran
# on /dev/full above.
begin full_file_system_keeps_old_files
m=$T/full
mkdir -p "$m"
if mount -t tmpfs -o size=64k plenum-e2e "$m" 2>/dev/null; then
	mnt=$m
	printf 'precious\n' > "$m/t.svg"
	mkdir "$m/data"
	printf 'old summary\n' > "$m/data/summary.tsv"
	dd if=/dev/zero of="$m/fill" bs=4096 count=64 2>/dev/null
	run template "$D" -o "$m/t.svg" --format svg
	expect_status 1
	expect_err "t.svg: write error: No space left on device"
	[ "$(cat "$m/t.svg")" = precious ] || fail "t.svg was changed by a failed write"
	run report "$D" --duration 10s --long 100s --releases 2 --data "$m/data" -o "$T/full-r.pdf"
	expect_status 1
	expect_err "No space left on device"
	[ "$(cat "$m/data/summary.tsv")" = "old summary" ] || fail "summary.tsv was changed"
	[ "$(ls -A "$m/data")" = summary.tsv ] || fail "left in data/: $(ls -A "$m/data" | head -3)"
	[ -z "$(ls -A "$m" | grep '^\.')" ] || fail "a temporary file was left: $(ls -A "$m")"
	umount "$m" && mnt=""
else
	echo "# skipped the tmpfs: mount refused; /dev/full was checked for every command"
fi
end

# A user who is not root, in a folder and on a file that are read-only.
begin read_only_folder_for_a_user
ro=$(mktemp -d "${TMPDIR:-/tmp}/plenum-ro.XXXXXX")
drop=""
if [ "$(id -u)" = 0 ] && command -v setpriv >/dev/null 2>&1; then
	drop="setpriv --reuid=nobody --regid=nogroup --clear-groups"
elif [ "$(id -u)" != 0 ]; then
	drop="env"
fi
if [ -n "$drop" ]; then
	cp "$D" "$ro/small.xml"
	printf 'old\n' > "$ro/old.ngc"
	mkdir "$ro/w"
	printf 'locked\n' > "$ro/w/locked.ngc"
	chmod 444 "$ro/w/locked.ngc"
	[ "$(id -u)" = 0 ] && chown -R nobody:nogroup "$ro"
	chmod 755 "$ro"
	chmod 555 "$ro"
	if ! $drop "$PLENUM" --version > /dev/null 2>&1; then
		echo "# skipped: the unprivileged user cannot run $PLENUM"
	else
		$drop "$PLENUM" gcode "$ro/small.xml" -o "$ro/old.ngc" > /dev/null 2> err
		rc=$?
		[ $rc -eq 1 ] || fail "writing into a read-only folder exited $rc"
		grep -q "old.ngc: cannot write in the folder .*: Permission denied" err || fail "message: $(cat err)"
		[ "$(cat "$ro/old.ngc")" = old ] || fail "old.ngc was changed"
		$drop "$PLENUM" gcode "$ro/small.xml" -o "$ro/new.ngc" > /dev/null 2> err
		[ $? -eq 1 ] && [ ! -e "$ro/new.ngc" ] || fail "a new file appeared in the read-only folder"
		$drop "$PLENUM" gcode "$ro/small.xml" -o "$ro/w/locked.ngc" > /dev/null 2> err
		rc=$?
		[ $rc -eq 1 ] || fail "replacing a read-only file exited $rc"
		grep -q "locked.ngc: cannot write: Permission denied" err || fail "message: $(cat err)"
		[ "$(cat "$ro/w/locked.ngc")" = locked ] || fail "locked.ngc was changed"
		[ -z "$(ls -A "$ro/w" | grep -v '^locked\.ngc$')" ] || fail "left in w/: $(ls -A "$ro/w")"
	fi
	chmod 755 "$ro"
else
	echo "# skipped: cannot drop privileges (no setpriv)"
fi
rm -rf "$ro"
end
