#!/bin/sh
# dps -i FILE (as python -i): the script runs, then the REPL goes on with
# its variables and functions, also after an error in it; the prompt shows
# mu or lambda when it is not the default 1, the banner both always; quit
# in the script still quits, a script that cannot be read opens no
# session; without a terminal the statements come from standard input.
. "${DPS_SRCDIR:-$(dirname "$0")/../..}/tests/tui/lib.sh"
cat >"$tmp/work/setup.dps" <<'EOF'
lambda = 4/3
def twice(x) { return 2 * x }
t = linear()
print "setup done"
EOF
printf 'x = 7\ny = no_such_name\nprint "not reached"\n' >"$tmp/work/broken.dps"
printf 'quit 3\n' >"$tmp/work/quits.dps"
run() {
	pane 100 30 "env TERM=tmux-256color LANG=C.UTF-8 HOME='$tmp/home' DPS_HISTFILE='$hist' '$dps' $1; echo \"[dps exited \$?]\"; sleep 60"
}

run '-i setup.dps'
wait_line 'setup done'
wait_for 'normal modes of a double pendulum, mu = 1, lambda = 1.333.'
wait_line 'dps lambda=1.333>'
type_text 'print twice(t.omega[2])'
keys Enter
wait_line '4.24264068712'
type_text 'lambda = 1'
keys Enter
wait_line 'dps>'
type_text 'mu = 0.5'
keys Enter
wait_line 'dps mu=0.5>'
keys C-d
wait_for '[dps exited 0]'

# an error in the script: said, and the REPL has what ran before it
run '-q -i broken.dps'
wait_for "broken.dps:2:5: error:"
wait_line 'dps>'
screen | grep -qx 'not reached' && fail "the script went on after its error"
type_text 'print x * 6'
keys Enter
wait_line '42'
keys C-d
wait_for '[dps exited 0]'

# quit in the script: no REPL
run '-i quits.dps'
wait_for '[dps exited 3]'
screen | grep -qF 'dps>' && fail "quit in the script still opened the REPL"

# no terminal: the statements after the script come from standard input
out=$(printf 'print twice(21)\n' | "$dps" -i "$tmp/work/setup.dps" 2>&1)
[ "$out" = "setup done
42" ] || fail "dps -i with standard input a pipe printed: $out"
# a script that cannot be read: said, no session (exit 1)
out=$(printf 'print 1\n' | "$dps" -i "$tmp/work/missing.dps" 2>&1)
rc=$?
[ $rc = 1 ] && [ "$out" = "dps: cannot read '$tmp/work/missing.dps': No such file or directory" ] ||
	fail "dps -i with a missing script: status $rc, printed: $out"
echo "dps -i tests passed"
