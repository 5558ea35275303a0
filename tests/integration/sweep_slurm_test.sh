#!/usr/bin/env bash
# `skyweave sweep --emit slurm` on a real single-node Slurm (issue 12, item 4): the test starts munged, slurmctld
# and slurmd on localhost with a slurm.conf of its own in a temporary folder (ports 33100..33199), submits the
# emitted script as a login node would (`bash sweep.sbatch`: the job array, then the merge job that depends on it),
# waits, compares sweep.csv with a local sweep's (wall-time columns excepted) and stops the daemons.
# Exit 77 (ctest SKIP_RETURN_CODE) with the reason when Slurm or munge is missing or the machine does not let the
# daemons start; never a silent pass. Usage: sweep_slurm_test.sh SKYWEAVE_BIN SOURCE_DIR
set -u
bin=$1
src=$2
skip() {
  echo "SKIP: $*"
  exit 77
}
for tool in munged munge sbatch squeue sinfo slurmctld slurmd python3; do
  command -v "$tool" >/dev/null || skip "$tool not found (scripts/install-test-deps installs Debian's slurm-wlm and munge)"
done
[ "$(id -u)" -eq 0 ] || skip "slurmd must run as root to start jobs as their user; this test runs as $(id -un)"

# shellcheck source=sweep_lib.sh
. "$(dirname "$0")/sweep_lib.sh"
tmp=$TMP
chmod 755 "$tmp"  # munged wants every folder above its socket searchable by all
logs() { tail -n 20 "$tmp"/log/*.log "$tmp"/munge/munged.log 2>/dev/null; }

# --- munge with a key of its own
mkdir -p "$tmp/munge" "$tmp/state" "$tmp/spool" "$tmp/log"
chmod 711 "$tmp/munge"
head -c 1024 /dev/urandom >"$tmp/munge/munge.key"
chmod 600 "$tmp/munge/munge.key"
socket=$tmp/munge/munge.socket
munged -F --socket="$socket" --key-file="$tmp/munge/munge.key" --pid-file="$tmp/munge/munged.pid" \
  --log-file="$tmp/munge/munged.log" --seed-file="$tmp/munge/munged.seed" >"$tmp/munge/munged.out" 2>&1 &
PIDS+=($!)
for _ in $(seq 50); do [ -S "$socket" ] && break; sleep 0.1; done
munge -S "$socket" -n | unmunge -S "$socket" >/dev/null 2>&1 || skip "munged did not start here: $(logs)"

# --- two free ports in 33100..33199 (the sweep tests' range)
read -r ctld_port slurmd_port < <(python3 - <<'PY'
import socket
def free(p):
    s = socket.socket()
    try:
        s.bind(("127.0.0.1", p)); return True
    except OSError:
        return False
    finally:
        s.close()
for p in range(33100, 33199, 2):
    if free(p) and free(p + 1):
        print(p, p + 1); break
PY
)
[ -n "${ctld_port:-}" ] || skip "no two free ports in 33100..33199"

node=$(hostname -s)
cat >"$tmp/slurm.conf" <<EOF
ClusterName=skyweavetest
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
SlurmUser=$(id -un)
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/log/slurmctld.log
SlurmdLogFile=$tmp/log/slurmd.log
ProctrackType=proctrack/pgid
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MpiDefault=none
SwitchType=switch/none
ReturnToService=2
NodeName=$node NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=sweeptest Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF=$tmp/slurm.conf
slurmctld -D -i >"$tmp/log/slurmctld.out" 2>&1 &
PIDS+=($!)
slurmd -D -N "$node" >"$tmp/log/slurmd.out" 2>&1 &
PIDS+=($!)
state=
for _ in $(seq 300); do  # the node registers within a few seconds (30 s at most)
  state=$(sinfo -h -n "$node" -o %t 2>/dev/null)
  [ "$state" = idle ] && break
  sleep 0.1
done
[ "$state" = idle ] || skip "slurmctld and slurmd did not bring the node up here (state '$state'): $(logs)"

# --- the sweep through Slurm, and the same sweep locally
scenario=$src/scenarios/three-mav.yaml
axis=vehicles.0.params.loiter_s=5,10
"$bin" sweep "$scenario" --set "$axis" --seeds 1..3 --jobs 2 --out "$tmp/slurm-sweep" --emit slurm >"$tmp/emit.log" 2>&1 ||
  fail "--emit slurm: exit $? ($(cat "$tmp/emit.log"))"
submitted=$(bash "$tmp/slurm-sweep/sweep.sbatch" 2>&1) || fail "submitting the script: $submitted"
echo "$submitted"
for _ in $(seq 1200); do  # at most 120 s: 6 runs of about a second, 2 at once, then the merge
  [ -z "$(squeue -h 2>/dev/null)" ] && [ -e "$tmp/slurm-sweep/sweep.csv" ] && break
  sleep 0.1
done
[ -e "$tmp/slurm-sweep/sweep.csv" ] || fail "no sweep.csv after 120 s: $(squeue 2>&1; ls "$tmp/slurm-sweep/slurm"; logs)"
ls "$tmp"/slurm-sweep/slurm/task-*.out >/dev/null 2>&1 || fail "Slurm wrote no task output"
[ "$(ls "$tmp"/slurm-sweep/slurm/task-*.out 2>/dev/null | wc -l)" -eq 6 ] || fail "not 6 array tasks: $(ls "$tmp/slurm-sweep/slurm")"
grep -q "6 runs: 6 finished" "$tmp"/slurm-sweep/slurm/merge-*.out 2>/dev/null ||
  fail "the merge job did not merge 6 finished runs: $(cat "$tmp"/slurm-sweep/slurm/merge-*.out 2>&1)"

"$bin" sweep "$scenario" --set "$axis" --seeds 1..3 --jobs 2 --out "$tmp/local" >"$tmp/local.log" 2>&1 ||
  fail "local sweep: exit $? ($(cat "$tmp/local.log"))"
diff <(without_wall_time "$tmp/local/sweep.csv") <(without_wall_time "$tmp/slurm-sweep/sweep.csv") >"$tmp/diff" ||
  fail "sweep.csv through Slurm differs from the local one: $(head -c 2000 "$tmp/diff")"

[ "$failures" -eq 0 ] || exit 1
echo "sweep: 6 runs as a Slurm job array with a dependent merge give the local sweep.csv"
