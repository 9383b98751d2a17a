# A throw-away single-node Slurm cluster on this machine, for the CI test and the benchmark
# (sourced, not run). As root, in a container without systemd or cgroups:
#   source tools/slurm/local_cluster.sh
#   cluster_install            # slurm-wlm and munge, only if missing
#   cluster_start "$work"      # munged, slurmctld, slurmd (localhost, 2 CPUs); exports SLURM_CONF
#   ...sbatch, squeue, scancel...
#   cluster_stop               # cancels every job, stops the daemons (call it from an EXIT trap)
# Everything (key, sockets, spool, state, logs) lives below $work, created fresh each time, and
# the ports are derived from the shell's pid, so runs never see one another's state.

cluster_pids=()
cluster_work=""

cluster_say() { echo "cluster: $*" >&2; }

cluster_install() {
  local missing=() p sudo=""
  for p in slurm-wlm munge; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [[ ${#missing[@]} -eq 0 ]] && return 0
  cluster_say "installing ${missing[*]}"
  [[ $(id -u) -eq 0 ]] || sudo=sudo
  DEBIAN_FRONTEND=noninteractive $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends \
    "${missing[@]}" >/dev/null
}

cluster_start() {
  local work=$1
  cluster_work=$work
  if [[ $(id -u) -ne 0 ]]; then
    cluster_say "the daemons run as root here (CI runs as root)"
    return 1
  fi
  mkdir -p "$work"/{munge-key,munge,ctld,spool,log}
  chmod 700 "$work/munge-key"
  chmod 755 "$work" "$work/munge"
  mungekey -c -k "$work/munge-key/munge.key" 2>/dev/null ||
    dd if=/dev/urandom of="$work/munge-key/munge.key" bs=1024 count=1 status=none
  chmod 400 "$work/munge-key/munge.key"
  local socket=$work/munge/munge.socket
  munged -F --force --key-file="$work/munge-key/munge.key" --socket="$socket" \
    --pid-file="$work/munge/munged.pid" --log-file="$work/log/munged.log" \
    --seed-file="$work/munge/munged.seed" 2>>"$work/log/munged.log" &
  cluster_pids+=($!)
  local i
  for i in $(seq 1 50); do [[ -S $socket ]] && break; sleep 0.1; done
  if [[ ! -S $socket ]]; then
    cluster_say "munged did not start"
    return 1
  fi
  local port=$((20000 + $$ % 20000))
  cat >"$work/slurm.conf" <<EOF
ClusterName=driftlabci
SlurmctldHost=localhost(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
SlurmctldPort=$port
SlurmdPort=$((port + 1))
StateSaveLocation=$work/ctld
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
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
ReturnToService=2
KillWait=10
NodeName=localhost NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN
PartitionName=ci Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF
  export SLURM_CONF=$work/slurm.conf
  slurmctld -D -i >>"$work/log/slurmctld.out" 2>&1 &
  cluster_pids+=($!)
  slurmd -D -N localhost >>"$work/log/slurmd.out" 2>&1 &
  cluster_pids+=($!)
  local state=""
  for i in $(seq 1 120); do
    state=$(sinfo -h -n localhost -o %T 2>/dev/null || true)
    [[ $state == idle ]] && break
    sleep 0.5
  done
  if [[ $state != idle ]]; then
    cluster_say "the node did not become idle (state '$state')"
    return 1
  fi
  cluster_say "up: localhost idle, 2 CPUs (SLURM_CONF=$SLURM_CONF)"
}

# Wait until job $1 has left the queue (at most $2 seconds, default 300).
cluster_wait_job() {
  local i limit=$((${2:-300} * 10))
  for ((i = 0; i < limit; i++)); do
    [[ -z $(squeue -h -j "$1" 2>/dev/null) ]] && return 0
    sleep 0.1
  done
  cluster_say "job $1 still queued after ${2:-300} s"
  return 1
}

cluster_stop() {
  if [[ -n ${SLURM_CONF:-} && -f ${SLURM_CONF} ]]; then
    # Jobs first (their slurmstepd would outlive slurmd), then the daemons, newest first.
    local jobs
    jobs=$(squeue -h -o %A 2>/dev/null | sort -u || true)
    if [[ -n $jobs ]]; then
      # shellcheck disable=SC2086
      scancel $jobs 2>/dev/null || true
      for _ in $(seq 1 30); do
        [[ -z $(squeue -h 2>/dev/null) ]] && break
        sleep 0.5
      done
    fi
  fi
  local i p alive
  for ((i = ${#cluster_pids[@]} - 1; i >= 0; i--)); do kill "${cluster_pids[i]}" 2>/dev/null || true; done
  for _ in $(seq 1 20); do
    alive=0
    for p in "${cluster_pids[@]}"; do kill -0 "$p" 2>/dev/null && alive=1; done
    [[ $alive -eq 0 ]] && break
    sleep 0.5
  done
  for p in "${cluster_pids[@]}"; do kill -9 "$p" 2>/dev/null || true; done
  for p in "${cluster_pids[@]}"; do wait "$p" 2>/dev/null || true; done
  cluster_pids=()
}

# The last lines of every log of the cluster (for a failed run).
cluster_dump_logs() {
  local f
  for f in "$cluster_work"/log/*; do
    [[ -f $f ]] || continue
    echo "----- $f (last 30 lines)" >&2
    tail -n 30 "$f" >&2
  done
}
