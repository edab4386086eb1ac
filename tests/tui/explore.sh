#!/bin/sh
# explore at 80x24, driven with keys and SGR mouse reports: seeds by Enter
# and by clicks, the energy, mu and the crossings turned, the NNM fixed
# points overlaid, help, an orbit selected (its lambda_max and history), save; then, back in the REPL, the table it
# returned: its NNM1 and NNM2 fixed points against nnm at the same
# amplitude (A2 and E to 1e-9), and poincare replaying its seeds gives the
# saved points bit for bit.  The terminal is given back (no alternate
# screen, no mouse reports) on q and Ctrl-C (which stops the statement and
# keeps the orbits).
. "${DPS_SRCDIR:-$(dirname "$0")/../..}/tests/tui/lib.sh"
TUI_W=80
TUI_H=24

# click X Y: a press and release of the first button at cell (X, Y), from 0
click() {
	type_text "$(printf '\033[<0;%d;%dM\033[<0;%d;%dm' $(($1 + 1)) $(($2 + 1)) $(($1 + 1)) $(($2 + 1)))"
}
# idle: no orbit or NNM search still computing
idle() {
	_i=0
	while screen | grep -qE '\(computing\)|NNMs\.\.\.'; do
		_i=$((_i + 1))
		[ "$_i" -gt 400 ] && fail "explore still computes after 20 s"
		sleep 0.05
	done
}
# given_back: the terminal out of the alternate screen, mouse reports off
given_back() {
	flags=$(tm display-message -p -t dps '#{alternate_on} #{mouse_any_flag} #{mouse_sgr_flag}')
	[ "$flags" = "0 0 0" ] || fail "after $1 the terminal is not given back (alternate, mouse, sgr: $flags)"
}

start
type_text 't = explore(E=-1.5)'
keys Enter
wait_for 'Poincare section dphi = 0 (+ to -), 200 crossings an orbit'
wait_for 'E -1.5 (Emin -2 Esep -1) mu 1 lambda 1  0 orbits'
flags=$(tm display-message -p -t dps '#{alternate_on} #{mouse_any_flag} #{mouse_sgr_flag}')
[ "$flags" = "1 1 1" ] || fail "explore is not on the alternate screen with SGR mouse reports ($flags)"

# seeds: Enter at the cursor, moved by arrows; a click; a click outside
keys Enter
wait_for '1 orbit '
keys Left Left Left Left Left Left Enter
wait_for '2 orbits'
click 30 11
wait_for '3 orbits'
click 0 0
wait_for 'click in the frame to seed'
idle

# the crossings, mu, the energy (coarse and fine)
keys C
wait_for '400 crossings an orbit'
keys c
wait_for '200 crossings an orbit'
keys M
wait_for 'mu 1.1 lambda 1 '
keys m
wait_for 'E -1.5 (Emin -2 Esep -1) mu 1 lambda 1 '
# a focus report is not Esc, a malformed mouse report not the keys - and M
tm send-keys -t dps -l "$(printf '\033[I\033[O\033[<0;-5;-5M')"
# nor a terminal's colour reply (OSC, ended by BEL or ST), a DCS reply, Alt+x
tm send-keys -t dps -l "$(printf '\033]11;rgb:0000/0000/0000\007\033]10;rgb:ffff/ffff/ffff\033\\\033P1$r0m\033\\')"
tm send-keys -t dps -l "$(printf '\033x')"
keys C
wait_for '400 crossings an orbit'
keys c
wait_for '200 crossings an orbit'
screen | grep -qF 'E -1.5 (Emin -2 Esep -1) mu 1 lambda 1 ' || fail "escape sequences read as keys"
keys +
wait_for 'E -1.4 (Emin'
keys ]
wait_for 'E -1.39 (Emin'
keys [
wait_for 'E -1.4 (Emin'
idle
screen | grep -qF '3 orbits' || fail "the orbits were not kept through E = -1.4"

# the NNM fixed points, the help, save
keys n
wait_for 'NNM1 stable' 20
wait_for 'NNM2 ' 20
idle
wait_for '5 orbits'
keys h
wait_for 'mouse click   seed an orbit there'
wait_for 'Ctrl-Z        suspend'
keys h
# o selects the orbit nearest the cursor with its lambda_max; t its history and back
keys o
wait_for 'selected: lambda_max' 20
keys t
wait_for 'lambda_max' 20
wait_for 't section  h help'
screen | grep -qF 'phi' || fail "the history has no phi legend"
keys +
wait_for 't goes back to the section'
keys t
wait_for 'E -1.4 (Emin'
keys s
wait_for 'saved explore-1.tsv and explore-1-seeds.tsv'
[ -s "$tmp/work/explore-1.tsv" ] && [ -s "$tmp/work/explore-1-seeds.tsv" ] || fail "no saved files"
# export: the image by gnuplot, or its script without gnuplot
keys e
if command -v gnuplot >/dev/null 2>&1; then
	wait_for 'exported explore-1.png' 20
	[ -s "$tmp/work/explore-1.png" ] || fail "no explore-1.png"
else
	wait_for 'wrote the gnuplot script explore-1.gp' 20
	[ -s "$tmp/work/explore-1.gp" ] || fail "no explore-1.gp"
fi
keys q
wait_line 'dps>'
given_back q

# the fixed points are nnm's orbits: A2 and E at the same A1 to 1e-9
type_text 'f = t[t.mode == 1]; a = nnm(mode=1, A1=f.phi0[1]); print "nnm1", len(f), abs(a.A2[1] - f.psi0[1]) < 1e-9, abs(a.E[1] - f.E[1]) < 1e-9, f.dpsi0[1]'
keys Enter
wait_line 'nnm1 1 1 1 0'
type_text 'f = t[t.mode == 2]; a = nnm(mode=2, A1=f.phi0[1]); print "nnm2", len(f), abs(a.A2[1] - f.psi0[1]) < 1e-9, abs(a.E[1] - f.E[1]) < 1e-9, f.E[1]'
keys Enter
wait_line 'nnm2 1 1 1 -1.4'
# poincare from the seeds gives the points explore saved, bit for bit
type_text 'u = t[t.mode == 0]; p = poincare(E=u.E[1], psi0=u.psi0, dpsi0=u.dpsi0, crossings=u.crossings[1]); s = load("explore-1.tsv")'
keys Enter
type_text 'print "replay", len(u), len(p), len(p) == len(s), max(abs(p.psi - s.psi)) == 0, max(abs(p.dpsi - s.dpsi)) == 0, max(abs(p.t - s.t)) == 0'
keys Enter
wait_line 'replay 3 600 1 1 1 1'
# and explore goes on from them
type_text 't2 = explore(E=-1.4, psi0=u.psi0, dpsi0=u.dpsi0)'
keys Enter
wait_for '3 orbits'
idle
# Ctrl-C: explore leaves, the statement stops, the orbits are kept
keys C-c
wait_for 'explore: interrupted: the 3 orbits shown are returned'
wait_line 'dps>'
given_back Ctrl-C
type_text 'print "kept", len(t2)'
keys Enter
wait_line 'kept 3'
# the rods of the call, not the session's
type_text 'explore E=-2 mu=2'
keys Enter
wait_for 'E -2 (Emin -3.5 Esep -1.5) mu 2 lambda 1  0 orbits'
keys q
wait_line 'dps>'
type_text 'print mu'
keys Enter
wait_line '1'
keys C-d
wait_for '[dps exited 0]'
