# A private one-node Slurm cluster for tests, from Debian's slurm-wlm and munge:
# its own munge key and socket, a slurm.conf with one node on 127.0.0.1 and
# free ports, and munged, slurmctld and slurmd in the foreground as children of
# the calling shell, all under one folder. Nothing of the system's Slurm or
# munge set-up (/etc/slurm, /etc/munge, /run/munge) is read or started.
# Source it, then:
#   cluster_start DIR     start the daemons; returns 1, saying why, when one
#                         exits or the node is not idle within 30 s (then
#                         print cluster_logs)
#   cluster_stop          stop them (safe to call twice, or before a start)
#   cluster_logs          print the tail of every daemon's log on stderr
# cluster_start exports SLURM_CONF, which sbatch, squeue and scontrol read.
# docs/scale-out.md, "The tested cluster", lists the settings and why.

cluster_pids=()
cluster_dir=""

cluster_logs() {
  [[ -n "$cluster_dir" ]] || return 0
  local f
  for f in "$cluster_dir"/log/*; do
    [[ -f "$f" ]] || continue
    echo "----- $f (last 40 lines)" >&2
    tail -n 40 "$f" >&2
  done
}

# Two free TCP ports on the loopback address, one a line.
cluster_free_ports() {
  python3 - <<'PY'
import socket
socks = [socket.socket() for _ in range(2)]
for s in socks:
    s.bind(("127.0.0.1", 0))
print(socks[0].getsockname()[1], socks[1].getsockname()[1])
PY
}

cluster_start() {
  cluster_dir=$1
  local d=$cluster_dir cmd
  for cmd in munged slurmctld slurmd sbatch squeue scontrol scancel; do
    command -v "$cmd" > /dev/null || {
      echo "slurm_cluster: $cmd not found; scripts/setup.sh installs slurm-wlm and munge" >&2
      return 1
    }
  done
  # munged insists on: a key readable by its user only, and a socket folder
  # everyone may enter, every folder above it too (it refuses one without
  # o+x: mktemp -d makes 0700 folders).
  mkdir -p "$d/munge" "$d/sock" "$d/state" "$d/spool/farmnode" "$d/log"
  chmod 755 "$d" "$d/sock"
  chmod 700 "$d/munge"
  head -c 1024 /dev/urandom > "$d/munge/munge.key"
  chmod 400 "$d/munge/munge.key"
  local ports ctld_port slurmd_port
  ports=$(cluster_free_ports) || return 1
  read -r ctld_port slurmd_port <<< "$ports"
  local user cpus
  user=$(id -un)
  cpus=$(nproc)
  cat > "$d/slurm.conf" <<EOF
ClusterName=dogwalktest
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=$user
SlurmdUser=$user
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$d/sock/munge.socket
StateSaveLocation=$d/state
SlurmdSpoolDir=$d/spool/%n
SlurmctldPidFile=$d/slurmctld.pid
SlurmdPidFile=$d/slurmd.pid
SlurmctldLogFile=$d/log/slurmctld.log
SlurmdLogFile=$d/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SwitchType=switch/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
SchedulerParameters=sched_interval=1
MessageTimeout=5
KillWait=2
MinJobAge=300
ReturnToService=2
NodeName=farmnode NodeAddr=127.0.0.1 NodeHostname=localhost CPUs=$cpus RealMemory=1000 State=UNKNOWN
PartitionName=farm Nodes=farmnode Default=YES MaxTime=INFINITE State=UP
EOF
  export SLURM_CONF=$d/slurm.conf
  # A test run inside a real Slurm job must not submit into that job's cluster.
  unset SLURM_JOB_ID SLURM_JOBID SLURM_ARRAY_JOB_ID SLURM_ARRAY_TASK_ID SLURM_CLUSTER_NAME

  munged -F --socket="$d/sock/munge.socket" --key-file="$d/munge/munge.key" \
    --pid-file="$d/munge/munged.pid" --seed-file="$d/munge/munged.seed" \
    --log-file="$d/log/munged.log" > "$d/log/munged.out" 2>&1 &
  cluster_pids+=($!)
  local i
  for ((i = 0; i < 100; i++)); do
    [[ -S "$d/sock/munge.socket" ]] && break
    kill -0 "${cluster_pids[0]}" 2> /dev/null || break
    sleep 0.1
  done
  [[ -S "$d/sock/munge.socket" ]] || { echo "slurm_cluster: munged did not create its socket" >&2; return 1; }
  slurmctld -D -i > "$d/log/slurmctld.out" 2>&1 &
  cluster_pids+=($!)
  slurmd -D -N farmnode > "$d/log/slurmd.out" 2>&1 &
  cluster_pids+=($!)
  local state=""
  for ((i = 0; i < 300; i++)); do
    state=$(sinfo -h -n farmnode -o %T 2> /dev/null || true)
    [[ "$state" == idle ]] && return 0
    local pid
    for pid in "${cluster_pids[@]}"; do
      kill -0 "$pid" 2> /dev/null || { echo "slurm_cluster: a daemon (pid $pid) exited" >&2; return 1; }
    done
    sleep 0.1
  done
  echo "slurm_cluster: node farmnode is '${state:-unknown}', not idle, after 30 s" >&2
  return 1
}

cluster_stop() {
  [[ ${#cluster_pids[@]} -gt 0 ]] || return 0
  local pid i alive
  # Jobs still queued or running (a test that failed half-way) are cancelled
  # first: their slurmstepd processes are not children of this shell.
  if scontrol ping > /dev/null 2>&1; then
    scancel --full --user="$(id -un)" 2> /dev/null || true
    for ((i = 0; i < 50; i++)); do
      [[ -z "$(squeue -h -o %i 2> /dev/null)" ]] && break
      sleep 0.1
    done
  fi
  # Only the daemons this shell started, by their pids; slurmctld first, so no
  # job is scheduled onto a node that is going away.
  for ((i = ${#cluster_pids[@]} - 1; i >= 0; i--)); do
    kill -TERM "${cluster_pids[i]}" 2> /dev/null || true
  done
  for ((i = 0; i < 50; i++)); do
    alive=0
    for pid in "${cluster_pids[@]}"; do kill -0 "$pid" 2> /dev/null && alive=1; done
    [[ $alive -eq 1 ]] || break
    sleep 0.1
  done
  for pid in "${cluster_pids[@]}"; do kill -KILL "$pid" 2> /dev/null || true; done
  wait "${cluster_pids[@]}" 2> /dev/null || true
  cluster_pids=()
}
