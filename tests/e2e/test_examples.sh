#!/bin/sh
# tests/e2e/test_examples.sh: every shell example of README.md and
# docs/*.md runs as its page shows it, and every marked figure in their
# prose is what the command gives (tools/examples.sh, docs/examples.md).
# First the runner itself: a true page passes, and a page with a wrong
# figure, a wrong output line and a failing command, or a plenum whose
# printed figure changed, fails with the page's line, expected and got.
. "$(dirname "$0")/lib.sh"

X=$ROOT/tests/e2e/examples
runner() {
	set +e
	PLENUM=$1 ROOT=$ROOT sh "$ROOT/tools/examples.sh" "$2" > "$T/out" 2> "$T/err"
	status=$?
}

begin examples/runner-passes-a-true-page
runner "$PLENUM" "$X/good.md"
expect_status 0
expect_out "examples: 2 run, 0 failed, 1 skipped (1 long"
expect_out "figures: 1 checked, 0 failed"
end

begin examples/runner-fails-a-wrong-page
runner "$PLENUM" "$X/bad.md"
expect_status 1
expect_out "bad.md:3: figure: the page says 1672.3, the command gives 1572.3 (tolerance 0.05"
expect_out "bad.md:7: expected: designs/small.xml: valid: 6 holes"
expect_out "    got: designs/small.xml: valid: 5 holes"
expect_out "bad.md:13: exit status 1, expected 0: plenum check no-such.xml"
expect_out "examples: 2 run, 2 failed"
expect_out "figures: 1 checked, 1 failed"
end

# A plenum that prints one figure differently (the valve's limit 0.1 Pa
# higher) fails the true page, at the figure and at the shown line.
begin examples/runner-fails-a-changed-plenum
cat > "$T/plenum" <<EOS
#!/bin/sh
"$PLENUM" "\$@" > "$T/wrapped" 2>&1
rc=\$?
sed 's/1572\.3 Pa/1572.4 Pa/; s/ 84\.95 l/ 84.96 l/' "$T/wrapped"
exit \$rc
EOS
chmod +x "$T/plenum"
runner "$T/plenum" "$X/good.md"
expect_status 1
expect_out "good.md:11: expected: five.xml: the valve open gives * Pa above ambient (*) with the air flow 84.95 l/min through these holes (glob)"
expect_out "good.md:18: figure: the page says 1572.3, the command gives 1572.4"
end

# The pages themselves, on the plain build; the sanitizer build runs only
# the runner's own tests above (the pages test the documentation, and the
# runner's budget in make check is the plain build's).
case $PLENUM in
*/asan/*) ;;
*)
	begin examples/pages
	set +e
	PLENUM=$PLENUM ROOT=$ROOT sh "$ROOT/tools/examples.sh" "$ROOT/README.md" "$ROOT"/docs/*.md > "$T/pages" 2>&1
	status=$?
	grep -v '^examples: .*: [0-9.]* s$' "$T/pages" | sed 's/^/#   /'
	[ "$status" -eq 0 ] || fail "tools/examples.sh README.md docs/*.md: exit status $status"
	end
	;;
esac
