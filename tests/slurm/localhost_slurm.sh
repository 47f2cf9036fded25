# shellcheck shell=bash
# A private single-node Slurm on localhost, for tests and measurements:
# munged, slurmctld and slurmd started as children of this shell, with their
# key, sockets, state, spool and logs under one folder and ports nobody
# listens on, so that it cannot clash with a Slurm (or munge) the machine
# already runs. Needs root (slurmd starts jobs as their users) and Debian's
# munge, slurmctld, slurmd and slurm-client.
#
# Source it, then:
#   slurm_up DIR      start everything under DIR (created), wait until the
#                     node is idle; exports SLURM_CONF for sbatch, squeue, ...
#   slurm_logs        print the daemons' logs (for a failure)
#   slurm_down        cancel every job, stop the daemons by their pids, and
#                     kill what is left of the jobs; safe to call twice
#
# Every wait is bounded; a daemon that does not come up is an error.

slurm_dir=
slurm_pids=()

# Waits until `command...` succeeds, polling every 0.2 s, for at most LIMIT
# seconds; 1 (and a message) when it never did. Slurm has no call that
# blocks until a node or job reaches a state, hence the polling.
wait_until() {
  local limit=$1 what=$2
  shift 2
  local deadline=$((SECONDS + limit))
  until "$@"; do
    if [ "$SECONDS" -ge "$deadline" ]; then
      echo "localhost slurm: gave up after ${limit} s waiting until $what" >&2
      return 1
    fi
    sleep 0.2
  done
}

# Two consecutive TCP ports in 20000..59999 that no socket on this machine
# uses (from /proc/net/tcp*, which every Linux has).
_slurm_free_ports() {
  local -A used=()
  local _slot local_address _rest candidate
  for table in /proc/net/tcp /proc/net/tcp6; do
    [ -r "$table" ] || continue
    while read -r _slot local_address _rest; do
      [[ $local_address == *:* ]] || continue
      used[$((16#${local_address##*:}))]=1
    done < "$table"
  done
  for _ in {1..200}; do
    candidate=$((20000 + RANDOM % 30000))
    if [ -z "${used[$candidate]:-}" ] && [ -z "${used[$((candidate + 1))]:-}" ]; then
      echo "$candidate $((candidate + 1))"
      return 0
    fi
  done
  echo "localhost slurm: no free pair of ports found" >&2
  return 1
}

# Running, and not a zombie that nobody has waited for yet.
_slurm_alive() {
  local stat
  { read -r stat < "/proc/$1/stat"; } 2> /dev/null || return 1
  stat=${stat##*) }
  [ "${stat%% *}" != Z ]
}

_slurm_start() {
  local name=$1
  shift
  "$@" > "$slurm_dir/log/$name.out" 2>&1 &
  slurm_pids+=($!)
  echo "localhost slurm: started $name (pid $!)" >&2
}

_slurm_node_idle() {
  local pid
  for pid in "${slurm_pids[@]}"; do
    _slurm_alive "$pid" || {
      echo "localhost slurm: daemon $pid died" >&2
      return 2
    }
  done
  [ "$(sinfo --noheader --nodes=localnode --format=%T 2> /dev/null)" = idle ]
}

slurm_up() {
  slurm_dir=$1
  mkdir -p "$slurm_dir"/{munge,state,spool,log}
  # munged wants every folder above its socket searchable by all, and its
  # key readable by itself alone.
  chmod 755 "$slurm_dir" "$slurm_dir/munge"
  local folder=$slurm_dir
  while [ "$folder" != / ]; do
    folder=$(dirname "$folder")
    if [ "$(( $(stat -c '%#a' "$folder") & 1 ))" -eq 0 ]; then
      echo "localhost slurm: $folder is not searchable by all (chmod o+x), which munged needs above its socket" >&2
      return 1
    fi
  done
  head -c 1024 /dev/urandom > "$slurm_dir/munge/munge.key"
  chmod 400 "$slurm_dir/munge/munge.key"
  local ports
  ports=$(_slurm_free_ports) || return 1
  local ctld_port=${ports% *} slurmd_port=${ports#* }
  cat > "$slurm_dir/slurm.conf" << EOF
ClusterName=roboflowlocal
SlurmctldHost=localhost
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
AuthType=auth/munge
AuthInfo=socket=$slurm_dir/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$slurm_dir/state
SlurmdSpoolDir=$slurm_dir/spool
SlurmctldPidFile=$slurm_dir/slurmctld.pid
SlurmdPidFile=$slurm_dir/slurmd.pid
SlurmctldLogFile=$slurm_dir/log/slurmctld.log
SlurmdLogFile=$slurm_dir/log/slurmd.log
MailProg=/bin/true
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
ReturnToService=2
# A cancelled job gets SIGTERM, then SIGKILL after this many seconds.
KillWait=5
# Finished jobs stay visible to squeue/scontrol for 10 minutes.
MinJobAge=600
NodeName=localnode NodeAddr=127.0.0.1 NodeHostname=localhost CPUs=$(nproc) State=UNKNOWN
PartitionName=local Nodes=localnode Default=YES MaxTime=INFINITE State=UP
EOF
  export SLURM_CONF=$slurm_dir/slurm.conf
  _slurm_start munged munged --foreground --key-file="$slurm_dir/munge/munge.key" \
    --socket="$slurm_dir/munge/munge.socket" --pid-file="$slurm_dir/munge/munged.pid" \
    --log-file="$slurm_dir/log/munged.log" --seed-file="$slurm_dir/munge/munged.seed"
  wait_until 20 "munged listens" test -S "$slurm_dir/munge/munge.socket" || return 1
  _slurm_start slurmctld slurmctld -D -c -f "$SLURM_CONF"
  _slurm_start slurmd slurmd -D -f "$SLURM_CONF" -N localnode
  wait_until 60 "node localnode is idle" _slurm_node_idle || return 1
  echo "localhost slurm: node localnode idle with $(nproc) CPUs (SLURM_CONF=$SLURM_CONF)" >&2
}

slurm_logs() {
  [ -n "$slurm_dir" ] || return 0
  local file
  for file in "$slurm_dir"/log/*; do
    [ -f "$file" ] || continue
    echo "----- $file (last 80 lines)"
    tail -n 80 "$file"
  done
}

# Processes started for this Slurm: they all have its SLURM_CONF in their
# environment (the daemons, the job steps and what the jobs ran).
# Read with builtins only, so that the scan does not see its own processes.
_slurm_leftovers() {
  local environ pid variables
  for environ in /proc/[0-9]*/environ; do
    pid=${environ#/proc/}
    pid=${pid%/environ}
    if [ "$pid" = $$ ] || [ "$pid" = "$BASHPID" ]; then continue; fi
    { mapfile -d '' variables < "$environ"; } 2> /dev/null || continue
    for variable in "${variables[@]}"; do
      if [ "$variable" = "SLURM_CONF=$slurm_dir/slurm.conf" ]; then
        _slurm_alive "$pid" && echo "$pid"
        break
      fi
    done
  done
}

_slurm_dead() { ! _slurm_alive "$1"; }

_slurm_queue_empty() { [ -z "$(squeue --noheader --format=%i 2> /dev/null)" ]; }

slurm_down() {
  [ -n "$slurm_dir" ] || return 0
  scancel --full --quiet --partition=local 2> /dev/null || true
  wait_until 30 "every job has ended" _slurm_queue_empty || true
  local pid
  # slurmd first, so that no new job step starts.
  for ((i = ${#slurm_pids[@]} - 1; i >= 0; i--)); do
    pid=${slurm_pids[i]}
    _slurm_alive "$pid" && kill -TERM "$pid"
    wait_until 20 "daemon $pid has stopped" _slurm_dead "$pid" || kill -KILL "$pid"
    wait "$pid" 2> /dev/null || true
  done
  slurm_pids=()
  for pid in $(_slurm_leftovers); do
    echo "localhost slurm: killing left-over process $pid ($(tr '\0' ' ' < "/proc/$pid/cmdline" 2> /dev/null))" >&2
    kill -KILL "$pid" 2> /dev/null || true
  done
  slurm_dir=
}
