#!/bin/sh
# tests/errors/writer.sh: the one writer of save, export= and save= (the
# policy in man/dps.1, FILES): the run's standard output named as a file is
# appended to, not replaced; a FIFO and a device are written in place and
# stay what they are; a symbolic link is kept and what it names written; a
# 0600 file stays 0600; a directory and a link to nothing are refused.  The
# expected contents are written out here by hand, not taken from dps.
set -u
dps=${DPS:-$(pwd)/src/dps}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/dps-writer.XXXXXX") || exit 99
trap 'rm -rf "$tmp"' EXIT
cd "$tmp" || exit 99
fail=0
bad() { echo "FAIL: $*"; fail=1; }
run() { ${DPS_WRAPPER:-} "$dps" --plot=none "$@"; }
plot='plot series([0, 1], [2, 3], label="s")'

# /dev/stdout while stdout is `>> log`: what the run prints, in order,
# after what log held; the file is neither replaced nor truncated
printf 'old\n' > log.txt
run -e 'print "before"; save table(a=[1]) "/dev/stdout"; print "after"' >> log.txt 2> err ||
	bad "save to /dev/stdout failed: $(cat err)"
[ "$(cat log.txt)" = "$(printf 'old\nbefore\na\n1\nafter')" ] ||
	bad "save to /dev/stdout under >> log.txt left: $(cat log.txt)"
printf 'old\n' > log.txt
run -e "$plot, save=\"/dev/stdout\"" -e 'print "after"' >> log.txt 2> err ||
	bad "save= to /dev/stdout failed: $(cat err)"
[ "$(cat log.txt)" = "$(printf 'old\nseries\tx\ty\ns\t0\t2\ns\t1\t3\nafter')" ] ||
	bad "save= to /dev/stdout under >> log.txt left: $(cat log.txt)"

# a FIFO: written in place for its reader, still a FIFO afterwards
for how in save export; do
	rm -f fifo got
	mkfifo fifo || exit 99
	cat fifo > got &
	reader=$!
	if [ $how = save ]; then
		run -e 'save table(a=[1, 2]) "fifo"' 2> err
	else
		run -e "$plot, export=\"fifo\"" 2> err
	fi
	rc=$?
	# the reader ends when dps closes the FIFO; it is stuck when dps
	# replaced the FIFO instead, so it gets 2 s
	i=0
	while kill -0 $reader 2> /dev/null && [ $i -lt 20 ]; do
		sleep 0.1
		i=$((i + 1))
	done
	kill $reader 2> /dev/null
	wait $reader
	[ $rc = 0 ] || bad "$how to a FIFO: status $rc: $(cat err)"
	[ -p fifo ] || bad "$how replaced the FIFO with: $(ls -l fifo)"
	if [ $how = save ]; then
		[ "$(cat got)" = "$(printf 'a\n1\n2')" ] || bad "the FIFO's reader got: $(cat got)"
	else
		grep -q '^plot \$s1' got || bad "the FIFO's reader got no gnuplot script: $(cat got)"
	fi
done

# a character device (root can make one: the null device, 1 3) stays one
if mknod null c 1 3 2> /dev/null; then
	run -e 'save table(a=[1]) "null"' -e "$plot, export=\"null\", save=\"null\"" 2> err ||
		bad "save and export to a null device: $(cat err)"
	[ -c null ] || bad "a character device was replaced: $(ls -l null)"
else
	echo "skip: cannot make a device node (not root)"
fi

# a symbolic link stays a link; the file it names gets the new contents
printf 'old\n' > real.tsv
ln -s real.tsv link.tsv
ln -s real.gp link.gp
printf 'old\n' > real.gp
run -e 'save table(b=[2]) "link.tsv"' -e "$plot, export=\"link.gp\"" 2> err || bad "save through a link: $(cat err)"
[ -L link.tsv ] && [ -L link.gp ] || bad "a link was replaced: $(ls -l link.tsv link.gp)"
[ "$(cat real.tsv)" = "$(printf 'b\n2')" ] || bad "the link's target holds: $(cat real.tsv)"
grep -q '^plot \$s1' real.gp || bad "export= through a link did not write its target"

# the old file's mode is kept (item 7), for save, export= and save=
for f in m.tsv m.gp p.tsv; do
	printf 'old\n' > $f
	chmod 600 $f
done
run -e 'save table(a=[1]) "m.tsv"' -e "$plot, export=\"m.gp\", save=\"p.tsv\"" 2> err || bad "save 0600: $(cat err)"
for f in m.tsv m.gp p.tsv; do
	[ "$(stat -c %a $f)" = 600 ] || bad "$f was 0600, is now $(stat -c %a $f)"
	[ "$(cat $f)" != old ] || bad "$f was not rewritten"
done
# a new file gets 0666 less the umask
(umask 027; run -e 'save table(a=[1]) "new.tsv"')
[ "$(stat -c %a new.tsv)" = 640 ] || bad "a new file under umask 027 is $(stat -c %a new.tsv), not 640"

# refused: a directory, a link to nothing; nothing is left behind
mkdir dir
ln -s nowhere dangling
run -e 'save table(a=[1]) "dir"' 2> err
[ $? = 1 ] && grep -q "cannot save 'dir': it is a directory" err || bad "save over a directory: $(cat err)"
run -e 'save table(a=[1]) "dangling"' 2> err
[ $? = 1 ] && grep -q "cannot save 'dangling': it is a symbolic link to a missing file" err ||
	bad "save through a dangling link: $(cat err)"
[ -L dangling ] && [ ! -e nowhere ] || bad "the dangling link was changed"
left=$(ls -A | grep -v -x -e err -e log.txt -e fifo -e got -e null -e 'real.*' -e 'link.*' \
	-e 'm.*' -e p.tsv -e new.tsv -e dir -e dangling)
[ -z "$left" ] || bad "temporary files left: $left"

[ $fail = 0 ] && echo "ok: the writer keeps stdout, FIFOs, devices, links and modes"
exit $fail
