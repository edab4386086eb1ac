# tests/mpi/mpirun.sh, sourced by the MPI tests: skip (77) without MPI;
# mpirun_dps N ARGS...: dps ARGS under mpirun -n N (oversubscribed: the
# tests run more ranks than cores; as root where Open MPI asks for it).
dps=${DPS:-$(pwd)/src/dps}
if [ -z "${DPS_MPIRUN:-}" ]; then
	echo "skip: dps is built without MPI (configure --with-mpi)"
	exit 77
fi
if [ "$(id -u)" = 0 ]; then
	OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
	export OMPI_ALLOW_RUN_AS_ROOT OMPI_ALLOW_RUN_AS_ROOT_CONFIRM
fi
# no MCA parameter files or tuning of whoever runs the tests; shared memory
# and loopback only
OMPI_MCA_btl=self,vader,tcp
export OMPI_MCA_btl
mpirun_dps() {
	n=$1
	shift
	"$DPS_MPIRUN" -n "$n" --oversubscribe "$dps" "$@"
}
tmp=$(mktemp -d "${TMPDIR:-/tmp}/dps-mpi.XXXXXX") || exit 99
trap 'rm -rf "$tmp"' EXIT
fail=0
bad() {
	echo "FAIL: $*"
	fail=1
}
# the pids of the ranks of this test's runs, with their rank: "pid rank"
ranks() {
	for p in $(pgrep -x dps); do
		r=$(tr '\0' '\n' 2>/dev/null <"/proc/$p/environ" | sed -n 's/^OMPI_COMM_WORLD_RANK=//p')
		case $(tr '\0' '\n' 2>/dev/null <"/proc/$p/environ" | sed -n 's/^DPS_MPI_TEST=//p') in
		"$tmp") [ -n "$r" ] && echo "$p $r" ;;
		esac
	done
}
DPS_MPI_TEST=$tmp
export DPS_MPI_TEST
