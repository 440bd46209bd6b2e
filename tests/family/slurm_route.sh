#!/usr/bin/env bash
# The Slurm route of a family build on a single-node cluster started here: munged, slurmctld
# and slurmd run as background processes from a config in a temp dir (no systemd), `isoquad
# plan` writes the jobs, submit.sh runs layout -> mesh array -> rom, and the ROM and every
# quad mesh must equal those of `isoquad build` (ROM compared without its provenance).
# Usage: slurm_route.sh ISOQUAD PARAMS_CSV BUILT_DIR BUILT_ROM WORK_DIR ROM_SAME_MODEL
# Exit 77 (skipped) when not root: slurmd must run as root here.
set -euo pipefail
isoquad=$1 csv=$2 built=$3 built_rom=$4 work=$5 same_model=$6

[ "$(id -u)" -eq 0 ] || { echo "slurm route: not root, skipped"; exit 77; }
for tool in munged slurmctld slurmd sbatch squeue scontrol scancel; do
  command -v "$tool" >/dev/null || { echo "slurm route: $tool missing (scripts/setup-debian.sh installs slurm-wlm munge)"; exit 1; }
done

rm -rf "$work"
mkdir -p "$work"/{munge,state,spool,log}
chmod 755 "$work" "$work/munge"
pids=()
# Every daemon runs under `timeout`: should this script be killed hard (SIGKILL, no trap),
# they still end by themselves. timeout passes the TERM of the cleanup on to them.
life=1500
cleanup() {
  local rc=$?
  trap - EXIT INT TERM
  if [ -n "${SLURM_CONF:-}" ] && [ ${#pids[@]} -gt 1 ]; then scancel --quiet --full --user=root 2>/dev/null || true; fi
  for ((i = ${#pids[@]} - 1; i >= 0; i--)); do kill "${pids[$i]}" 2>/dev/null || true; done
  for p in "${pids[@]}"; do wait "$p" 2>/dev/null || true; done
  if [ "$rc" -ne 0 ]; then
    echo "slurm route: failed (rc $rc); daemon and job logs:"
    tail -n 20 "$work"/log/* 2>/dev/null || true
  fi
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

# munge: a fresh key and socket of our own.
dd if=/dev/urandom of="$work/munge/munge.key" bs=1024 count=1 status=none
chmod 400 "$work/munge/munge.key"
timeout "$life" munged -F --force --key-file="$work/munge/munge.key" --socket="$work/munge/munge.socket" \
  --pid-file="$work/munge/munged.pid" --log-file="$work/log/munged.log" --seed-file="$work/munge/seed" \
  >"$work/log/munged.out" 2>&1 &
pids+=($!)
for _ in $(seq 50); do [ -S "$work/munge/munge.socket" ] && break; sleep 0.1; done

# Two free TCP ports, so a cluster (or another run of this test) elsewhere on the machine is not disturbed.
read -r ctld_port d_port < <(/usr/bin/python3 -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("127.0.0.1", 0))
print(*[x.getsockname()[1] for x in s])')
host=$(hostname -s)
cat >"$work/slurm.conf" <<CONF
ClusterName=isoquadtest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$d_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$work/munge/munge.socket
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/log/slurmctld.log
SlurmdLogFile=$work/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
MpiDefault=none
ReturnToService=2
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
MinJobAge=3600
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) RealMemory=1000 State=UNKNOWN
PartitionName=isoquad Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$work/slurm.conf
timeout "$life" slurmctld -D -i >"$work/log/slurmctld.out" 2>&1 &
pids+=($!)
timeout "$life" slurmd -D >"$work/log/slurmd.out" 2>&1 &
pids+=($!)
for _ in $(seq 100); do
  sinfo -h -o %t 2>/dev/null | grep -qx idle && break
  sleep 0.2
done
sinfo -h -o %t | grep -qx idle || { echo "slurm route: the node did not come up"; exit 1; }

# The jobs, exactly as a user on a cluster would submit them.
"$isoquad" plan "$csv" -o "$work/route.iqrom" --quads-out "$work/quads"
ids=$("$work/quads/slurm/submit.sh")
echo "slurm route: jobs $ids"
read -r layout_id mesh_id rom_id <<<"$ids"
for _ in $(seq 1800); do
  [ -z "$(squeue -h -j "$layout_id,$mesh_id,$rom_id" 2>/dev/null)" ] && break
  sleep 0.5
done
for id in $layout_id $mesh_id $rom_id; do
  states=$(scontrol show job "$id" | grep -o 'JobState=[A-Z_]*' | sort -u)
  [ "$states" = "JobState=COMPLETED" ] || { echo "slurm route: job $id: $states"; exit 1; }
done

# Same quads, file by file, and the same ROM.
count=0
for obj in "$work"/quads/*.obj; do
  name=$(basename "$obj")
  cmp "$built/$name" "$obj" || { echo "slurm route: $name differs from isoquad build's"; exit 1; }
  count=$((count + 1))
done
[ "$count" -gt 1 ] || { echo "slurm route: the route wrote no quad meshes"; exit 1; }
"$same_model" "$built_rom" "$work/route.iqrom" "$work/stripped"
echo "slurm route: $count quad meshes and the ROM identical to isoquad build's"
