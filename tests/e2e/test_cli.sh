#!/bin/sh
# tests/e2e/test_cli.sh: the command-line contract checked by behaviour.
# Every option a command's man page lists, and every option its bash
# completion offers, is taken by its parser (no usage error names it), the
# values the completion offers are accepted, and options on neither list
# are refused; the usage synopsis lists every option of the man page and
# the parser takes all it lists; --help and the man page give the defaults
# and units; `plenum help X` is `plenum X --help`; -V prints the version;
# --quiet leaves stderr empty on a success; --json gives one object a line
# whose keys are those docs/json.md lists; the man pages render without a
# warning.  Needs man (man-db), groff, bash and jq (make test-tools).
. "$(dirname "$0")/lib.sh"

B=${BUILD:-$ROOT/build}
MANDIR=$B/man
BASHCOMP=$B/completion/plenum.bash
SMALL=$ROOT/designs/small.xml
DEF=$ROOT/designs/default.xml
cmds=$(cd "$ROOT/src/cli" && ls cmd_*.c | sed 's/^cmd_//; s/\.c$//')
mkdir -p "$T/cwd"
# The probes run here: a value that is taken as a file name goes nowhere.
cd "$T/cwd" || exit 1

# The sentinel ends every probe with a usage error of its own, so that no
# command body runs: the parser reads options in order and stops at the
# first it refuses.
SENTINEL=--zz-not-an-option

# probe CMD ARGS...: runs plenum CMD ARGS... SENTINEL in a scratch folder,
# leaving the first line of its stderr in $first.
probe() {
	c=$1
	shift
	"$PLENUM" "$c" "$@" "$SENTINEL" > "$T/out" 2> "$T/err" < /dev/null
	status=$?
	first=
	read -r first < "$T/err" || true
}
# refused OPT: the last probe's stderr says the parser refused OPT.
refused() {
	case $first in
	*"unknown option '$1'"* | *"$1 needs a value"* | *"$1 takes no value"*) return 0 ;;
	esac
	return 1
}

# man_options CMD: "NAME ARG" per option of the man page's OPTIONS section
# (ARG "-" for a flag), short forms included, as man renders them.
man_options() {
	LC_ALL=C MANWIDTH=200 man -l "$MANDIR/plenum-$1.1" 2> /dev/null | col -b |
		awk '/^OPTIONS/ { on = 1; next } /^[A-Z]/ { on = 0 }
		     on && /^       -/ {
			n = split($0, w, /[ ,]+/); k = 0
			for (i = 1; i <= n; i++) if (w[i] != "") t[++k] = w[i]
			arg = (t[k] !~ /^-/) ? t[k] : "-"
			for (i = 1; i <= k; i++) if (t[i] ~ /^-/) print t[i], arg
		     }'
}
# synopsis_options CMD: "NAME ARG" per option in the usage synopsis of
# `plenum CMD --help` (ARG "-" for a flag), its lines up to the first blank
# one; another program's line (track's ffmpeg) is left out.
synopsis_options() {
	"$PLENUM" "$1" --help 2> /dev/null | awk 'NR > 1 && $0 == "" { exit } !/ffmpeg/' |
		sed 's/^usage://' | tr ' ' '\n' | awk 'NF' |
		awk '{ w[++n] = $0 }
		     END { for (i = 1; i <= n; i++) {
			o = w[i]; sub(/^\[/, "", o)
			if (o !~ /^--?[a-z]/) continue
			flag = (o ~ /\]$/); sub(/\]$/, "", o)
			arg = (flag || i == n || w[i + 1] ~ /^[[-]/) ? "-" : w[i + 1]
			sub(/\]$/, "", arg); print o, arg } }'
}
# man_pairs CMD: "LONG SHORT" per option of the man page (SHORT "-" when
# it has none).
man_pairs() {
	LC_ALL=C MANWIDTH=200 man -l "$MANDIR/plenum-$1.1" 2> /dev/null | col -b |
		awk '/^OPTIONS/ { on = 1; next } /^[A-Z]/ { on = 0 }
		     on && /^       -/ { s = "-"; l = ""
			n = split($0, w, /[ ,]+/)
			for (i = 1; i <= n; i++) if (w[i] ~ /^--/) l = w[i]; else if (w[i] ~ /^-./) s = w[i]
			print l, s }'
}
# comp_words CMD WORD...: what the bash completion offers for the last WORD
# after `plenum CMD`, one a line.
comp_words() {
	bash -c '. "$1"; shift; COMP_WORDS=(plenum "$@"); COMP_CWORD=$((${#COMP_WORDS[@]} - 1))
	         _plenum; printf "%s\n" "${COMPREPLY[@]}"' sh "$BASHCOMP" "$@" 2>&1
}
# comp_values CMD OPT...: "OPT VALUE" for each value the completion offers
# after each OPT, in one shell.
comp_values() {
	bash -c '. "$1"; c=$2; shift 2
	         for o; do COMP_WORDS=(plenum "$c" "$o" ""); COMP_CWORD=3; _plenum
	                   for v in "${COMPREPLY[@]}"; do printf "%s %s\n" "$o" "$v"; done; done' \
		sh "$BASHCOMP" "$@" 2>&1
}

# ---- every listed option is taken, the rest refused ----

begin cli/generated-files
for c in $cmds; do
	[ -s "$MANDIR/plenum-$c.1" ] || fail "no man page plenum-$c.1"
done
[ -s "$MANDIR/plenum.1" ] || fail "no plenum.1"
[ -s "$BASHCOMP" ] || fail "no bash completion"
[ -s "$B/completion/_plenum" ] || fail "no zsh completion"
end

all_options=""
for c in $cmds; do
	begin "cli/$c-options-taken"
	man_options "$c" > "$T/man.$c"
	[ "$(wc -l < "$T/man.$c")" -ge 3 ] || fail "the man page lists $(wc -l < "$T/man.$c") options"
	comp_words "$c" - | sort -u > "$T/comp.$c"
	[ "$(wc -l < "$T/comp.$c")" -ge 3 ] || fail "the completion offers $(cat "$T/comp.$c" | tr '\n' ' ')"
	comp=" $(tr '\n' ' ' < "$T/comp.$c") "
	inman=" $(awk '{ print $1 }' "$T/man.$c" | tr '\n' ' ') "
	while read -r o arg; do
		if [ "$arg" = - ]; then probe "$c" "$o"; else
			case $o in --*) probe "$c" "$o=1" ;; *) probe "$c" "$o" 1 ;; esac
		fi
		refused "$o" && fail "the man page lists $o ${arg#-}, the parser says: $first"
		case $comp in *" $o "*) ;; *) fail "$o is in the man page, not in the completion" ;; esac
	done < "$T/man.$c"
	while read -r o; do
		all_options="$all_options $o"
		# what the man page lists has been tried above
		case $inman in *" $o "*) continue ;; *) fail "$o is in the completion, not in the man page" ;; esac
		probe "$c" "$o"
		if refused "$o"; then
			probe "$c" "$o=1"
			refused "$o" && fail "the completion offers $o, the parser says: $first"
		fi
	done < "$T/comp.$c"
	# the values the completion offers for an option are taken as they are
	# shellcheck disable=SC2046
	comp_values "$c" $(awk '$2 != "-" && $1 ~ /^--/ { print $1 }' "$T/man.$c") > "$T/vals"
	while read -r o v; do
		case $v in */* | .* | "") continue ;; esac # files and folders
		[ -e "$v" ] && continue
		probe "$c" "$o=$v"
		case $first in *"$o"*) fail "$o $v, offered by the completion: $first" ;; esac
	done < "$T/vals"
	end

	# The synopsis is made from the table: it lists every option the man
	# page lists (but --help) by its long or its short name, and the parser
	# takes every option it lists.
	begin "cli/$c-synopsis-lists-every-option"
	synopsis_options "$c" > "$T/syn.$c"
	[ "$(wc -l < "$T/syn.$c")" -ge 2 ] || fail "the synopsis lists $(wc -l < "$T/syn.$c") options"
	syn=" $(awk '{ print $1 }' "$T/syn.$c" | tr '\n' ' ') "
	man_pairs "$c" > "$T/pairs.$c"
	[ "$(wc -l < "$T/pairs.$c")" -ge 3 ] || fail "the man page pairs $(wc -l < "$T/pairs.$c") options"
	while read -r l s; do
		[ "$l" = --help ] && continue
		case $syn in *" $l "* | *" $s "*) ;; *) fail "$l is in the man page, not in the synopsis" ;; esac
	done < "$T/pairs.$c"
	while read -r o arg; do
		if [ "$arg" = - ]; then probe "$c" "$o"; else
			case $o in --*) probe "$c" "$o=1" ;; *) probe "$c" "$o" 1 ;; esac
		fi
		refused "$o" && fail "the synopsis lists $o ${arg#-}, the parser says: $first"
		case " $(tr '\n' ' ' < "$T/comp.$c") " in *" $o "*) ;; *) fail "$o is in the synopsis, not in the completion" ;; esac
	done < "$T/syn.$c"
	end
done

begin cli/synopsis-values
# evaluate's hand-written synopsis once lacked --nominal, which it takes
synopsis_options evaluate > "$T/syn"
grep -qx -- '--nominal -' "$T/syn" || fail "evaluate: no --nominal in $(tr '\n' ' ' < "$T/syn")"
grep -qx -- '--releases K' "$T/syn" || fail "evaluate: no --releases K"
# a required option is unbracketed, an optional one bracketed
"$PLENUM" report --help | sed -n 1p > "$T/u"
grep -q '^usage: plenum report DESIGN -o OUT.pdf \[--seed N\] ' "$T/u" || fail "report: $(cat "$T/u")"
# wrapped at 80 columns under the first argument
"$PLENUM" gcode --help | awk '$0 == "" { exit } { print }' > "$T/u"
[ "$(wc -l < "$T/u")" -ge 3 ] || fail "gcode's synopsis is $(wc -l < "$T/u") lines"
awk 'length($0) > 80' "$T/u" | grep -q . && fail "gcode's synopsis passes 80 columns"
sed 1d "$T/u" | grep -v '^                    \[-' | grep -q . && fail "gcode: a line not under DESIGN: $(sed 1d "$T/u" | grep -v '^                    \[-' | head -1)"
end

# Each option of any command, and a few of none, is tried on the next two
# commands (in turn) that list it nowhere: each must refuse it.
all_options=$(printf '%s\n' $all_options --frobnicate --no-such --verbose -Z | sort -u)
ncmds=$(echo $cmds | wc -w)
for c in $cmds; do
	echo " $(awk '{ print $1 }' "$T/man.$c" | tr '\n' ' ') $(tr '\n' ' ' < "$T/comp.$c") " > "$T/listed.$c"
done
begin cli/options-on-neither-list-refused
j=0
tried=0
for o in $all_options; do
	j=$((j + 1))
	k=0
	left=2
	for c in $cmds $cmds; do
		k=$((k + 1))
		[ "$k" -gt $((j % ncmds)) ] && [ "$left" -gt 0 ] || continue
		read -r listed < "$T/listed.$c"
		case " $listed " in *" $o "*) continue ;; esac
		probe "$c" "$o"
		left=$((left - 1))
		tried=$((tried + 1))
		[ "$status" -eq 2 ] || fail "$c $o: exit status $status"
		case $first in *"unknown option '$o'"*) ;; *) fail "$c: $o is on neither list, and taken: $first" ;; esac
	done
done
[ "$tried" -ge 100 ] || fail "only $tried tried"
end

begin cli/abbreviations-refused
probe evaluate --rel=4
grep -qF "unknown option '--rel'; did you mean --releases?" "$T/err" || fail "--rel: $(head -1 "$T/err")"
end

# ---- help, version ----

for c in $cmds; do
	begin "cli/help-$c-equals-$c-help"
	run help "$c"
	expect_status 0
	cp "$T/out" "$T/help1"
	run "$c" --help
	expect_status 0
	cmp -s "$T/out" "$T/help1" || fail "plenum help $c differs from plenum $c --help"
	grep -q "^usage: plenum $c" "$T/help1" || fail "no usage line"
	end
done

begin cli/help-and-version
run help
expect_status 0
cp "$T/out" "$T/h"
run --help
cmp -s "$T/out" "$T/h" || fail "plenum help differs from plenum --help"
run help frobnicate
expect_status 2
expect_err "unknown command 'frobnicate'"
v=$(sed -n 's/^#define PLENUM_VERSION "\(.*\)"/\1/p' "$ROOT/include/plenum/common.h")
run -V
expect_status 0
[ "$(cat "$T/out")" = "plenum $v" ] || fail "-V printed '$(cat "$T/out")'"
run --version
[ "$(cat "$T/out")" = "plenum $v" ] || fail "--version printed '$(cat "$T/out")'"
end

# ---- the man pages and the completions ----

begin cli/man-pages-render
for f in "$MANDIR"/*.1; do
	w=$(groff -man -Tutf8 -ww -z "$f" 2>&1)
	[ -z "$w" ] || fail "$(basename "$f"): $w"
	LC_ALL=C MANWIDTH=80 man -l "$f" > "$T/page" 2> "$T/manerr" || fail "man -l $f failed"
	[ -s "$T/manerr" ] && fail "man -l $(basename "$f"): $(head -2 "$T/manerr")"
	grep -q '^NAME' "$T/page" || fail "$(basename "$f") has no NAME"
	grep -q '^EXIT STATUS' "$T/page" || fail "$(basename "$f") has no EXIT STATUS"
done
LC_ALL=C MANWIDTH=80 man -l "$MANDIR/plenum-evaluate.1" | col -b > "$T/page"
grep -q '^       plenum-evaluate - score the chaotic coverage J' "$T/page" || fail "NAME: $(sed -n 4p "$T/page")"
grep -q -- '--releases K' "$T/page" || fail "no --releases K"
# --duration's entry gives its unit and its default, each a sentence
groff -man -Tutf8 -ww -z "$MANDIR/plenum-evaluate.1" > "$T/w" 2>&1
[ -s "$T/w" ] && fail "groff warns: $(head -2 "$T/w")"
awk '/^       --duration DUR/ { on = 1; next } on && /^       -/ { exit } on' "$T/page" |
	tr -s ' \t\n' '   ' > "$T/entry"
grep -qF 'simulated time per release.' "$T/entry" || fail "--duration: $(cat "$T/entry")"
grep -qF 'Units: ms, s, min, h.' "$T/entry" || fail "--duration has no units: $(cat "$T/entry")"
grep -qF 'Default: 30s.' "$T/entry" || fail "--duration has no default: $(cat "$T/entry")"
end

# --help gives the one line, the default and the units of each option
begin cli/help-defaults-and-units
run evaluate --help
expect_status 0
grep -qx '  --releases K     release points per design (default: 128)' "$T/out" ||
	fail "--releases: $(grep -- '--releases' "$T/out")"
awk '/^  --pressure P/ { on = 1; print; next } on && /^  -/ { exit } on' "$T/out" | tr -s ' \t\n' '   ' > "$T/entry"
grep -qF '(units: Pa, kPa, mmH2O, inH2O)' "$T/entry" || fail "--pressure: $(cat "$T/entry")"
grep -qF '(default: 30s)' "$T/out" || fail "no (default: 30s) for --duration"
# the default is no longer written into the prose as well
grep -c 'default' "$T/out" > "$T/n"
[ "$(grep -c '(default: ' "$T/out")" -eq "$(cat "$T/n")" ] || fail "a default in the prose: $(grep default "$T/out" | grep -v '(default: ' | head -1)"
run optimise --help
grep -q '^  --algorithm NAME       the search (default: esch)$' "$T/out" ||
	fail "--algorithm: $(grep -- '--algorithm' "$T/out")"
end

# The drill lists' text names the four kinds of drill, its examples quoted
# as a shell needs them, and each example is a list the parser takes.
begin cli/drill-list-examples
# (without hyphenation; a line may still break after a word's hyphen)
MANROFFOPT=-rHY=0 LC_ALL=C MANWIDTH=200 man -l "$MANDIR/plenum-optimise.1" 2> /dev/null | col -b |
	tr -s ' \t\n' '   ' | sed 's/\([a-z]\)- \([a-z]\)/\1-\2/g' > "$T/page"
for k in 'Number drills' 'letter drills (A to Z)' 'fractional-inch drills' 'metric drills'; do
	grep -qF "$k" "$T/page" || fail "--drills does not name $k"
done
for d in '#40,#35,#30,#25' '#40-#25' A-F 1/16in-1/4in 2.0mm-3.5mm; do
	case $d in '#'*) q="'$d'" ;; *) q=$d ;; esac
	grep -qF -- "$q" "$T/page" || fail "the man page has no example $q"
	run random -n 3 --drills "$d" -o "$T/d.xml"
	expect_status 0
done
end

begin cli/bash-completion
[ "$(comp_words ev)" = evaluate ] || fail "plenum ev<TAB>: $(comp_words ev)"
[ "$(comp_words evaluate --mo)" = --model ] || fail "evaluate --mo<TAB>: $(comp_words evaluate --mo)"
[ "$(comp_words evaluate --model "" | tr '\n' ' ')" = "physical paper driven " ] ||
	fail "evaluate --model <TAB>: $(comp_words evaluate --model "" | tr '\n' ' ')"
# bash splits --dialect=g at the '=' (COMP_WORDBREAKS)
[ "$(comp_words gcode --dialect = g | tr '\n' ' ')" = "grbl generic " ] ||
	fail "gcode --dialect=g<TAB>: $(comp_words gcode --dialect = g | tr '\n' ' ')"
[ "$(comp_words help tr)" = track ] || fail "plenum help tr<TAB>: $(comp_words help tr)"
(cd "$ROOT/designs" && comp_words check sm) > "$T/c"
[ "$(cat "$T/c")" = small.xml ] || fail "check sm<TAB> in designs/: $(cat "$T/c")"
end

begin cli/zsh-completion-parses
if command -v zsh > /dev/null 2>&1; then
	zsh -n "$B/completion/_plenum" 2> "$T/z" || fail "zsh -n: $(head -3 "$T/z")"
fi
for c in $cmds; do
	grep -q "^	$c)" "$B/completion/_plenum" || fail "no case for $c"
done
end

# ---- --quiet and --json ----

# A frame with a bright spot, for track.
awk 'BEGIN { print "P2"; print "32 24"; print "255"
             for (y = 0; y < 24; y++) { l = ""
               for (x = 0; x < 32; x++) l = l " " ((x - 16)^2 + (y - 12)^2 < 5 ? 250 : 10)
               print l } }' > "$T/f.pgm"
cat > "$T/spec.xml" <<EOF
<?xml version="1.0" encoding="UTF-8"?>
<study xmlns="urn:plenum:study:1" name="tiny" seed="3">
  <base design="$DEF"/>
  <axes><holes values="6"/></axes>
  <cell random="2" seeds="1" evaluations="4"/>
  <evaluation releases="2" duration="10s"/>
</study>
EOF
Q=$T/q
mkdir -p "$Q"
# success CMD: the arguments of a quick run of CMD that succeeds.
success() {
	case $1 in
	random) echo "random -n 3 -o $Q/r.xml" ;;
	check) echo "check $SMALL $DEF" ;;
	convert) echo "convert $SMALL -o $Q/c.tsv" ;;
	simulate) echo "simulate $SMALL --duration 2s -o $Q/s.tsv" ;;
	evaluate) echo "evaluate $SMALL $DEF --releases 2 --duration 10s" ;;
	optimise) echo "optimise $SMALL --evals 3 --releases 2 --duration 10s -o $Q/o.xml" ;;
	template) echo "template $SMALL -o $Q/t.svg" ;;
	gcode) echo "gcode $DEF -o $Q/g.ngc" ;;
	export) echo "export $SMALL -o $Q/e.drl" ;;
	report) echo "report $SMALL -o $Q/r.pdf --releases 2 --duration 10s --long 100s" ;;
	track) echo "track $T/f.pgm $T/f.pgm -o $Q/t.csv" ;;
	calibrate) echo "calibrate $DEF --drill #32 --pressure 13mmH2O --deflection 4.5mm --halving 40 -o $Q/cal.xml" ;;
	study) echo "study $T/spec.xml -o $Q/study" ;;
	esac
}

for c in $cmds; do
	begin "cli/$c-quiet"
	args=$(success "$c")
	[ -n "$args" ] || fail "no quick run of $c in this test"
	# shellcheck disable=SC2086
	run $args --quiet
	expect_status 0
	[ -s "$T/err" ] && fail "--quiet wrote to stderr: $(head -2 "$T/err")"
	end
done

# Without --quiet the commands that say what they wrote do say it.
begin cli/not-quiet-says-it
for c in random simulate gcode export report track calibrate; do
	# shellcheck disable=SC2086
	run $(success "$c")
	expect_status 0
	[ -s "$T/err" ] || fail "$c says nothing on stderr without --quiet"
done
end

# doc_keys CMD WHEN: the keys docs/json.md lists for CMD, those listed
# "always" when WHEN is "always", else all.
doc_keys() {
	awk -v cmd="$1" -v when="$2" -F'|' '
		/^## / { on = ($0 == "## " cmd); next }
		on && /^\| `/ { k = $2; gsub(/[ `]/, "", k); w = $5; gsub(/^ +| +$/, "", w)
		                if (when != "always" || w == "always") print k }' "$ROOT/docs/json.md"
}

json_cmds="check evaluate optimise calibrate gcode export report track study"
for c in $json_cmds; do
	begin "cli/$c-json"
	# shellcheck disable=SC2086
	run $(success "$c") --json
	expect_status 0
	[ -s "$T/out" ] || fail "no output"
	doc_keys "$c" always > "$T/always"
	doc_keys "$c" all > "$T/listed"
	[ -s "$T/always" ] || fail "docs/json.md has no keys for $c"
	jq -c . < "$T/out" > /dev/null 2> "$T/jq" || fail "not JSON lines: $(head -2 "$T/jq")"
	/usr/bin/python3 -m json.tool --json-lines < "$T/out" > /dev/null 2>&1 || fail "json.tool --json-lines refuses it"
	n=0
	while IFS= read -r line; do
		n=$((n + 1))
		printf '%s\n' "$line" | jq -e 'type == "object"' > /dev/null || fail "line $n is not an object"
		printf '%s\n' "$line" | jq -r 'keys_unsorted[]' > "$T/keys"
		while read -r k; do
			grep -qxF "$k" "$T/listed" || fail "line $n: key $k is not in docs/json.md"
		done < "$T/keys"
		while read -r k; do
			grep -qxF "$k" "$T/keys" || fail "line $n: key $k, listed always, is missing"
		done < "$T/always"
	done < "$T/out"
	case $c in check|evaluate) want=2 ;; track|study|export|gcode|calibrate|report|optimise) want=1 ;; esac
	[ "$n" -eq "$want" ] || fail "$n lines, expected $want"
	end
done

begin cli/json-values
# shellcheck disable=SC2046
run $(success check) --json
[ "$(jq -r '.holes' < "$T/out" | tr '\n' ' ')" = "5 20 " ] || fail "holes: $(jq -r .holes < "$T/out")"
# shellcheck disable=SC2046
run $(success gcode) --json
[ "$(jq -r '.holes' < "$T/out")" = 20 ] || fail "gcode holes: $(cat "$T/out")"
[ "$(jq -r '.programs | length' < "$T/out")" = "$(jq -r '.tools' < "$T/out")" ] ||
	fail "one program per tool: $(cat "$T/out")"
for p in $(jq -r '.programs[]' < "$T/out"); do [ -s "$p" ] || fail "$p not written"; done
# shellcheck disable=SC2046
run $(success calibrate) --json
near "$(jq -r .jet_coefficient < "$T/out")" 0.683 0.0005 || fail "jet coefficient: $(cat "$T/out")"
run export "$SMALL" -o - --format csv --json
expect_status 2
expect_err "--json and -o - cannot both use standard output"
end

begin cli/stdout-data-stderr-messages
run random -n 3 -o -
expect_status 0
grep -q '^<?xml' "$T/out" || fail "the design is not on stdout"
run random -n 3 -o "$Q/x.xml"
[ -s "$T/out" ] && fail "a message on stdout: $(head -1 "$T/out")"
expect_err "plenum: wrote 3 holes to $Q/x.xml"
run random -n 1 -o "$Q/x1.xml"
expect_err "plenum: wrote 1 hole to"
end
