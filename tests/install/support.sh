#!/bin/sh
# support.sh: the shell and editor support says what the program says.
#   - the word lists of editors/vim/syntax/dps.vim and editors/nano/dps.nanorc
#     are exactly the program's keywords, commands, functions and starting
#     variables (`dps --list-names`, read from the lexer's and the command
#     table's own lists);
#   - where vim is there: it detects *.dps and highlights each of those names
#     in its group, and a comment, a string and numbers;
#   - nano's regular expressions compile (grep -E: both are POSIX EREs with
#     GNU's \< \>) and match whole words only;
#   - completion/dps offers --plot's modes as the program takes them, and
#     where bash-completion is there: the options of `dps --help`, the modes
#     after --plot=, .dps files, folders and the scripts of the search path,
#     and nothing for a script's arguments.
set -u
dps=${DPS:-$(pwd)/src/dps}
srcdir=$(cd "${DPS_SRCDIR:-.}" && pwd) || exit 99
tmp=$(mktemp -d "${TMPDIR:-/tmp}/dps-support.XXXXXX") || exit 99
trap 'rm -rf "$tmp"' EXIT INT TERM
unset DPS_PATH
fail=0
checks=0
skipped=

"$dps" --list-names >"$tmp/names" || { echo "FAIL: dps --list-names: exit status $?"; exit 1; }
for kind in keyword command function variable; do
	sed -n "s/^$kind //p" "$tmp/names" | LC_ALL=C sort >"$tmp/$kind"
	[ -s "$tmp/$kind" ] || { echo "FAIL: dps --list-names gives no $kind"; exit 1; }
done

# same_set WHAT FILE-WANT FILE-GOT
same_set() {
	checks=$((checks + 1))
	LC_ALL=C sort -u "$3" >"$3.sorted"
	if ! cmp -s "$2" "$3.sorted"; then
		echo "FAIL: $1: differs from dps --list-names (- the program, + the file):"
		diff "$2" "$3.sorted" | sed -n 's/^</  -/p; s/^>/  +/p'
		fail=1
	fi
}

# --- Vim: the words of each `syn keyword` group (not the contained TODO)
vim_syn=$srcdir/editors/vim/syntax/dps.vim
awk -v dir="$tmp" '
	$1 == "syn" && $2 == "keyword" && $4 != "contained" {
		g = $3
		if (g ~ /^dps(Statement|Conditional|Repeat|Define|Operator|Constant)$/) k = "keyword"
		else if (g == "dpsCommand") k = "command"
		else if (g == "dpsFunction") k = "function"
		else if (g == "dpsVariable") k = "variable"
		else { print "unknown group " g > (dir "/vim.bad"); next }
		for (i = 4; i <= NF; i++) print $i > (dir "/vim." k)
	}' "$vim_syn"
[ -f "$tmp/vim.bad" ] && { echo "FAIL: $vim_syn: $(cat "$tmp/vim.bad")"; fail=1; }
for kind in keyword command function variable; do
	touch "$tmp/vim.$kind"
	same_set "$vim_syn: the ${kind}s" "$tmp/$kind" "$tmp/vim.$kind"
done

# --- Vim itself, when it has syntax highlighting: each name alone on a line
# of a .dps file is in its group
if command -v vim >/dev/null 2>&1 && vim --version 2>/dev/null | grep -q '+syntax'; then
	cat "$tmp/keyword" "$tmp/command" "$tmp/function" "$tmp/variable" >"$tmp/sample.dps"
	printf '%s\n' '# a comment TODO' 'x = "a\tb %g"' 'y = 1e-3 + .5' >>"$tmp/sample.dps"
	(cd "$tmp" && vim -u NONE -N -i NONE -es --cmd "set rtp^=$srcdir/editors/vim" \
		-c 'filetype on' -c 'syntax on' -c 'e sample.dps' \
		-c 'let r = [&filetype]' \
		-c 'for l in range(1, line("$")) | call add(r, synIDattr(synID(l, 1, 1), "name") . "|" . synIDattr(synID(l, col([l, "$"]) - 1, 1), "name")) | endfor' \
		-c 'call writefile(r, "vim.out")' -c 'qa!') </dev/null >/dev/null 2>&1
	checks=$((checks + 1))
	if [ "$(head -n 1 "$tmp/vim.out" 2>/dev/null)" != dps ]; then
		echo "FAIL: vim does not give sample.dps the filetype dps (ftdetect/dps.vim)"
		fail=1
	else
		{
			sed 's/.*/dpsKeyword/' "$tmp/keyword"
			sed 's/.*/dpsCommand/' "$tmp/command"
			sed 's/.*/dpsFunction/' "$tmp/function"
			sed 's/.*/dpsVariable/' "$tmp/variable"
			printf '%s\n' dpsComment dpsString dpsNumber
		} >"$tmp/vim.want"
		# a line's first and last characters; the keywords' groups are one
		sed 1d "$tmp/vim.out" | awk -F'|' '{
			if ($1 ~ /^dps(Statement|Conditional|Repeat|Define|Operator|Constant)$/ && $1 == $2) print "dpsKeyword"
			else if ($1 == "dpsComment" && $2 == "dpsTodo") print "dpsComment"
			else if ($1 == "" && $2 == "dpsString") print "dpsString"
			else if ($1 == "" && $2 == "dpsNumber") print "dpsNumber"
			else if ($1 == $2) print $1
			else print $1 "/" $2 }' >"$tmp/vim.got"
		if ! cmp -s "$tmp/vim.want" "$tmp/vim.got"; then
			echo "FAIL: vim highlights sample.dps otherwise (line: want got):"
			paste -d ' ' "$tmp/vim.want" "$tmp/vim.got" | cat -n | awk '$2 != $3' | sed 's/^/  /'
			fail=1
		fi
	fi
else
	skipped="$skipped vim"
fi

# --- nano: the words of each "\<(a|b|...)\>" colour rule
nanorc=$srcdir/editors/nano/dps.nanorc
checks=$((checks + 1))
grep -q '^syntax dps "\\\.dps\$"$' "$nanorc" || { echo "FAIL: $nanorc: no 'syntax dps \"\\.dps\$\"'"; fail=1; }
sed -n 's/^color [a-z,]* "\(.*\)"$/\1/p' "$nanorc" >"$tmp/nano.re"
[ -s "$tmp/nano.re" ] || { echo "FAIL: $nanorc: no colour rules"; fail=1; }
while IFS= read -r re; do
	checks=$((checks + 1))
	echo x | grep -E -e "$re" >/dev/null 2>&1
	[ $? -le 1 ] || { echo "FAIL: $nanorc: the regular expression $re does not compile"; fail=1; }
done <"$tmp/nano.re"
i=0
grep '^\\<(' "$tmp/nano.re" | grep -v 'TODO' | while IFS= read -r re; do
	i=$((i + 1))
	echo "$re" | sed 's/^\\<(\(.*\))\\>$/\1/' | tr '|' '\n' | LC_ALL=C sort >"$tmp/nano.list.$i"
	echo "$re" >"$tmp/nano.re.$i"
done
for kind in keyword command function variable; do
	checks=$((checks + 1))
	hit=
	for l in "$tmp"/nano.list.*; do
		cmp -s "$tmp/$kind" "$l" && hit=$l
	done
	if [ -z "$hit" ]; then
		echo "FAIL: $nanorc: no rule lists exactly the ${kind}s of dps --list-names:"
		tr '\n' '|' <"$tmp/$kind" | sed 's/|$//; s/^/  /'
		echo
		fail=1
		continue
	fi
	# whole words: each name matches, the name inside a longer one does not
	re=$(cat "$(echo "$hit" | sed 's/nano\.list/nano.re/')")
	while IFS= read -r w; do
		if ! echo "$w" | grep -qxE -e "$re" || echo "x$w ${w}_" | grep -qE -e "$re"; then
			echo "FAIL: $nanorc: the ${kind} rule does not match '$w' as a whole word"
			fail=1
		fi
	done <"$tmp/$kind"
done
for l in "$tmp"/nano.list.*; do
	known=
	for kind in keyword command function variable; do
		cmp -s "$tmp/$kind" "$l" && known=1
	done
	checks=$((checks + 1))
	[ -n "$known" ] || { echo "FAIL: $nanorc: a word rule that is no kind of dps --list-names: $(cat "$(echo "$l" | sed 's/nano\.list/nano.re/')")"; fail=1; }
done

# --- bash completion: --plot's modes are the program's
completion=$srcdir/completion/dps
"$dps" --plot=? >/dev/null 2>"$tmp/plot.err"
sed -n "s/^dps: --plot must be \(.*\), not '?'$/\1/p" "$tmp/plot.err" | sed 's/ or /, /' | tr -d ',' | tr ' ' '\n' |
	LC_ALL=C sort >"$tmp/modes"
checks=$((checks + 1))
[ -s "$tmp/modes" ] || { echo "FAIL: dps --plot=? does not name the modes: $(cat "$tmp/plot.err")"; fail=1; }
awk '/^\t--plot\)/ { on = 1; next } on && /compgen -W/ { print; exit }' "$completion" |
	sed "s/.*compgen -W '\([^']*\)'.*/\1/" | tr ' ' '\n' >"$tmp/completion.modes"
same_set "$completion: the modes of --plot" "$tmp/modes" "$tmp/completion.modes"
while IFS= read -r m; do
	checks=$((checks + 1))
	"$dps" --plot="$m" -e 'x = 1' </dev/null >/dev/null 2>&1 || { echo "FAIL: dps --plot=$m is refused"; fail=1; }
done <"$tmp/modes"

# --- bash completion in bash, with bash-completion's helpers
bash_completion=
for f in /usr/share/bash-completion/bash_completion /usr/local/share/bash-completion/bash_completion; do
	[ -f "$f" ] && { bash_completion=$f; break; }
done
if command -v bash >/dev/null 2>&1 && [ -n "$bash_completion" ]; then
	mkdir "$tmp/here" "$tmp/here/folder" "$tmp/lib" "$tmp/bin"
	: >"$tmp/here/mine.dps"
	: >"$tmp/here/notes.txt"
	: >"$tmp/lib/libscript.dps"
	printf '#!/bin/sh\nexec "%s" "$@"\n' "$dps" >"$tmp/bin/dps"
	chmod +x "$tmp/bin/dps"
	# the long options of --help, as a reader of it sees them
	"$dps" --help | grep -o -- '--[a-z][-a-z]*=\{0,1\}' | LC_ALL=C sort -u >"$tmp/options"
	cat >"$tmp/complete.bash" <<'EOF'
. "$1"
. "$2"
# c LINE: what completing at the end of LINE offers, one per line
c() {
	COMP_LINE=$1
	COMP_POINT=${#COMP_LINE}
	# words as readline makes them, with = a word of its own
	read -r -a COMP_WORDS <<<"${COMP_LINE//=/ = }"
	[[ $COMP_LINE == *' ' || $COMP_LINE == *= ]] && COMP_WORDS+=("")
	COMP_CWORD=$((${#COMP_WORDS[@]} - 1))
	COMPREPLY=()
	_dps dps "${COMP_WORDS[COMP_CWORD]}" "${COMP_WORDS[COMP_CWORD - 1]}" 2>/dev/null
	printf '%s\n' "${COMPREPLY[@]}" | LC_ALL=C sort -u | sed '/^$/d'
}
cd "$3/here" || exit 1
export DPS_PATH=$3/lib
echo "== dps --";        c 'dps --'
echo "== dps --plot=";   c 'dps --plot='
echo "== dps --plot t";  c 'dps --plot t'
echo "== dps ";          c 'dps '
echo "== dps -e x ";     c 'dps -e x '
echo "== dps --plot text "; c 'dps --plot text '
echo "== dps mine.dps "; c 'dps mine.dps '
echo "== dps mine.dps --"; c 'dps mine.dps --'
EOF
	PATH="$tmp/bin:$PATH" bash "$tmp/complete.bash" "$bash_completion" "$completion" "$tmp" >"$tmp/complete.out" 2>&1
	{
		echo "== dps --"; cat "$tmp/options"
		echo "== dps --plot="; cat "$tmp/modes"
		echo "== dps --plot t"; grep '^t' "$tmp/modes"
		echo "== dps "; printf '%s\n' folder libscript.dps mine.dps
		echo "== dps -e x "; printf '%s\n' folder libscript.dps mine.dps
		echo "== dps --plot text "; printf '%s\n' folder libscript.dps mine.dps
		echo "== dps mine.dps "
		echo "== dps mine.dps --"
	} >"$tmp/complete.want"
	checks=$((checks + 1))
	if ! diff -u "$tmp/complete.want" "$tmp/complete.out" >"$tmp/complete.diff"; then
		echo "FAIL: completion/dps completes otherwise (- want, + got):"
		sed 1,2d "$tmp/complete.diff" | sed 's/^/  /'
		fail=1
	fi
else
	skipped="$skipped bash-completion"
fi

[ -n "$skipped" ] && echo "note: not here, so not run:$skipped"
[ $fail = 0 ] && echo "PASS: the shell and editor support agrees with the program ($checks checks)"
exit $fail
