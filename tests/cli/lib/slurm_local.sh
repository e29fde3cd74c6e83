# A private one-node Slurm cluster on localhost for a test (bash; source it, don't run it).
#
#   source tests/cli/lib/slurm_local.sh
#   trap slurm_local_stop EXIT
#   slurm_local_start || { echo "SKIP: $SLURM_LOCAL_ERROR"; exit 77; }
#   id=$(sbatch --parsable --array=0-3 --wrap 'hostname')
#   slurm_local_wait_job "$id" 60
#
# Everything (munge key and socket, slurm.conf, state, spool, logs, pid files) lives in one
# mktemp -d folder, $SLURM_LOCAL_DIR, and the daemons listen on free random ports, so the cluster
# needs no /etc files or services and does not meet a system Slurm or another test's cluster.
# Needs root (slurmd runs jobs as their submitter, munged must own its key). Call
# slurm_local_start in the calling shell itself, not in $(...) or a pipeline: it records the
# daemons' pids and exports SLURM_CONF there. On failure it sets SLURM_LOCAL_ERROR to a one-line
# reason, prints the tail of the relevant log to stderr and returns 1. On success
# SLURM_LOCAL_NODE is the node's name (this host's short name) and SLURM_CONF is exported.
# SLURM_LOCAL_EXTRA_CONF (lines) is appended to slurm.conf; SLURM_LOCAL_TIMEOUT (s, default 30)
# bounds the wait for the node to be idle. SLURM_LOCAL_KEEP=1 keeps the folder after
# slurm_local_stop (for reading the logs).

SLURM_LOCAL_DIR=""
SLURM_LOCAL_ERROR=""
SLURM_LOCAL_NODE=""
_slurm_local_old_conf=__unset__

# Record why starting failed, show the daemon's log that says more, and stop what did start (so
# a caller without the trap leaks nothing). $2 names the daemon: its captured stdout/stderr
# (log/NAME.out, which under -D/-F also holds what came before its log file opened) or else its
# log file. The one-line reason gets its last fatal (else error, else any) line. Returns 1.
_slurm_local_fail() {
  local why="$1" name="${2-}" log="" hint
  if [ -n "$name" ]; then
    log="$SLURM_LOCAL_DIR/log/$name.out"
    [ -s "$log" ] || log="$SLURM_LOCAL_DIR/log/$name.log"
  fi
  if [ -n "$log" ] && [ -s "$log" ]; then
    hint="$(grep -i 'fatal' "$log" | tail -n 1)"
    [ -n "$hint" ] || hint="$(grep -i 'error' "$log" | grep -vi 'initialization failed' | tail -n 1)"
    [ -n "$hint" ] || hint="$(grep . "$log" | tail -n 1)"
    why="$why: $hint"
  fi
  SLURM_LOCAL_ERROR="$why"
  echo "slurm_local: $why" >&2
  if [ -n "$log" ] && [ -s "$log" ]; then
    echo "slurm_local: last lines of $log:" >&2
    tail -n 25 "$log" | sed 's/^/  | /' >&2
  fi
  slurm_local_stop
  return 1
}

# A TCP port in 20000-30000 that nothing uses (listening or connected) and not in "$@".
_slurm_local_free_port() {
  local port used i
  used="$(ss -Htan 2>/dev/null | awk '{ n = split($4, a, ":"); print a[n] }')"
  for i in $(seq 1 200); do
    port=$((20000 + RANDOM % 10001))
    case " $* " in *" $port "*) continue ;; esac
    grep -qx "$port" <<<"$used" || { echo "$port"; return 0; }
  done
  return 1
}

# Is the pid recorded in $SLURM_LOCAL_DIR/run/$1.pid alive and still that program?
_slurm_local_alive() {
  local pid
  pid="$(cat "$SLURM_LOCAL_DIR/run/$1.pid" 2>/dev/null)" || return 1
  [ -n "$pid" ] && [ "$(cat "/proc/$pid/comm" 2>/dev/null)" = "$1" ]
}

# Start a daemon in the foreground (-D/-F) in the background, so its pid is known at once and an
# early death is noticed; its output goes to a file so it never holds the caller's stdout open.
_slurm_local_spawn() {
  local name="$1"; shift
  SLURM_LOCAL_DIR="$SLURM_LOCAL_DIR" "$@" </dev/null >"$SLURM_LOCAL_DIR/log/$name.out" 2>&1 &
  echo $! >"$SLURM_LOCAL_DIR/run/$name.pid"
}

slurm_local_start() {
  local d host cpus ctld_port slurmd_port i state cmd
  SLURM_LOCAL_ERROR=""
  # Refusals before anything exists: set the reason, nothing to stop.
  if [ -n "$SLURM_LOCAL_DIR" ]; then
    SLURM_LOCAL_ERROR="already started (in $SLURM_LOCAL_DIR)"; echo "slurm_local: $SLURM_LOCAL_ERROR" >&2; return 1
  fi
  [ "$(id -u)" -eq 0 ] || { SLURM_LOCAL_ERROR="needs root (slurmd and munged run as root here)"; echo "slurm_local: $SLURM_LOCAL_ERROR" >&2; return 1; }
  # The daemons live in /usr/sbin, which a non-login PATH may lack.
  case ":$PATH:" in *:/usr/sbin:*) ;; *) PATH="$PATH:/usr/sbin" ;; esac
  for cmd in munged munge unmunge slurmctld slurmd scontrol sinfo squeue scancel ss; do
    command -v "$cmd" >/dev/null || {
      SLURM_LOCAL_ERROR="'$cmd' is not installed"; echo "slurm_local: $SLURM_LOCAL_ERROR" >&2; return 1; }
  done
  _slurm_local_old_conf="${SLURM_CONF-__unset__}"

  # mktemp -d gives mode 0700: munged refuses key, socket and log folders others can write to.
  SLURM_LOCAL_DIR="$(mktemp -d "${TMPDIR:-/tmp}/slurm_local.XXXXXX")" || { SLURM_LOCAL_ERROR="mktemp -d failed"; return 1; }
  d="$SLURM_LOCAL_DIR"
  mkdir -p "$d"/{munge,log,run,ctld_state,slurmd_spool} && chmod 0700 "$d"/munge || { _slurm_local_fail "cannot make folders in $d"; return 1; }

  # --- munge: its own key, socket, pid, log and seed; Slurm is pointed at the socket below.
  dd if=/dev/urandom of="$d/munge/munge.key" bs=1024 count=1 status=none &&
    chmod 0400 "$d/munge/munge.key" && chown root:root "$d/munge/munge.key" ||
    { _slurm_local_fail "cannot write the munge key"; return 1; }
  # --force: munged refuses a socket folder not every user can enter (ours is 0700, fine as only
  # root talks to it); -F: stay in the foreground so $! is munged itself.
  _slurm_local_spawn munged munged -F --force --socket="$d/munge/munge.socket" \
    --key-file="$d/munge/munge.key" --pid-file="$d/munge/munged.pid" \
    --log-file="$d/log/munged.log" --seed-file="$d/munge/munged.seed" --num-threads=2
  for i in $(seq 1 50); do
    munge -n --socket="$d/munge/munge.socket" 2>/dev/null | unmunge --socket="$d/munge/munge.socket" >/dev/null 2>&1 && break
    _slurm_local_alive munged || break
    sleep 0.2
  done
  munge -n --socket="$d/munge/munge.socket" 2>/dev/null | unmunge --socket="$d/munge/munge.socket" >/dev/null 2>&1 || {
    _slurm_local_fail "munged did not start (or cannot encode/decode a credential)" munged; return 1; }

  # --- slurm.conf for this host as the only node.
  host="$(hostname -s)"; cpus="$(nproc)"
  SLURM_LOCAL_NODE="$host"
  ctld_port="$(_slurm_local_free_port)" && slurmd_port="$(_slurm_local_free_port "$ctld_port")" ||
    { _slurm_local_fail "no free TCP port in 20000-30000"; return 1; }
  cat >"$d/slurm.conf" <<EOF
# Written by tests/cli/lib/slurm_local.sh: a throw-away one-node cluster.
ClusterName=slurmlocal
# name(address): 127.0.0.1 so it works even where the host name does not resolve.
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
# Both auth/munge and cred/munge read the socket from AuthInfo.
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$d/munge/munge.socket
StateSaveLocation=$d/ctld_state
SlurmdSpoolDir=$d/slurmd_spool
SlurmctldPidFile=$d/run/slurmctld.pidfile
SlurmdPidFile=$d/run/slurmd.pidfile
SlurmctldLogFile=$d/log/slurmctld.log
SlurmdLogFile=$d/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
# No cgroups (containers often lack them), no accounting, no MPI plugin, no mail.
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
MailProg=/bin/true
# Cores, not whole nodes, are allocated: several 1-CPU array tasks run at once.
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
# A node that comes back (or reports a topology other than CPUs=N) is usable, not drained.
ReturnToService=2
SlurmdParameters=config_overrides
# Finished jobs leave slurmctld's memory soon (squeue then no longer knows them).
MinJobAge=10
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=1000 State=UNKNOWN
PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF
  # A caller's own settings (later lines win).
  [ -z "${SLURM_LOCAL_EXTRA_CONF:-}" ] || printf '%s\n' "$SLURM_LOCAL_EXTRA_CONF" >>"$d/slurm.conf"
  export SLURM_CONF="$d/slurm.conf"

  # --- the daemons, foreground (-D) in the background; -c: cold start, no saved state.
  _slurm_local_spawn slurmctld slurmctld -D -c -f "$SLURM_CONF"
  for i in $(seq 1 50); do
    scontrol ping 2>/dev/null | grep -q 'is UP' && break
    _slurm_local_alive slurmctld || break
    sleep 0.2
  done
  scontrol ping 2>/dev/null | grep -q 'is UP' || {
    _slurm_local_fail "slurmctld did not start (port $ctld_port)" slurmctld; return 1; }
  # -N: the node name slurm.conf gives this host, even if the host name were to differ.
  _slurm_local_spawn slurmd slurmd -D -c -f "$SLURM_CONF" -N "$host"

  # Ready when the node has registered and is idle (ReturnToService=2 lets UNKNOWN go idle).
  state=""
  for i in $(seq 1 "$(( ${SLURM_LOCAL_TIMEOUT:-30} * 2 ))"); do
    state="$(sinfo -h -n "$host" -o %T 2>/dev/null | head -n 1)"
    [ "$state" = idle ] && break
    _slurm_local_alive slurmd || break
    sleep 0.5
  done
  if [ "$state" != idle ]; then
    if ! _slurm_local_alive slurmd; then
      _slurm_local_fail "slurmd exited while starting" slurmd
    else
      # Alive but not registered: slurmctld's side (e.g. why it rejected the node) matters too.
      echo "slurm_local: last lines of slurmctld.log:" >&2; tail -n 10 "$d/log/slurmctld.log" | sed 's/^/  | /' >&2
      _slurm_local_fail "node $host not idle after ${SLURM_LOCAL_TIMEOUT:-30} s (state '${state:-none}')" slurmd
    fi
    return 1
  fi
  return 0
}

# Pids of this cluster's job steps: slurmstepd (it inherits SLURM_LOCAL_DIR from slurmd) and job
# processes (SLURM_JOB_ID and this SLURM_CONF); nothing else carries these markers.
_slurm_local_strays() {
  local d="$SLURM_LOCAL_DIR" f pid
  # One grep over every environ (-z: NUL-separated entries), as forking per process is slow.
  {
    grep -lzxF "SLURM_LOCAL_DIR=$d" /proc/[0-9]*/environ 2>/dev/null
    grep -lzxF "SLURM_CONF=$d/slurm.conf" /proc/[0-9]*/environ 2>/dev/null | xargs -r grep -lz '^SLURM_JOB_ID=' 2>/dev/null
  } | sort -u | while read -r f; do
    pid="${f#/proc/}"; pid="${pid%/environ}"
    [ "$pid" != "$$" ] && [ "$pid" != "${BASHPID:-$$}" ] || continue
    case "$(cat "/proc/$pid/comm" 2>/dev/null)" in munged | slurmctld | slurmd) continue ;; esac
    echo "$pid"
  done
}

# Wait up to $1 quarter-seconds until none of the pids "${@:2}" exists. A zombie still exists:
# strays are waited for until init has reaped them; our own daemons, which only `wait` can reap,
# are checked with _slurm_local_wait_exit instead.
_slurm_local_wait_gone() {
  local n="$1" pid i left; shift
  for i in $(seq 1 "$n"); do
    left=0
    for pid in "$@"; do [ -d "/proc/$pid" ] && left=1; done
    [ "$left" -eq 0 ] && return 0
    sleep 0.25
  done
  return 1
}

# Wait up to $1 quarter-seconds until process $2 has exited (gone, or a zombie).
_slurm_local_wait_exit() {
  local i
  for i in $(seq 1 "$1"); do
    [ -d "/proc/$2" ] || return 0
    [ "$(sed 's/.*) //' "/proc/$2/stat" 2>/dev/null | cut -c1)" = Z ] && return 0
    sleep 0.25
  done
  return 1
}

# Stop the cluster: cancel its jobs, let their steps end, end slurmd, slurmctld and munged (TERM,
# then KILL after 10 s), remove the folder. Harmless twice or without a start, and always returns
# 0, so it can be an EXIT trap under set -e.
slurm_local_stop() {
  local d="$SLURM_LOCAL_DIR" name pid i strays
  [ -n "$d" ] && [ -d "$d" ] || { SLURM_LOCAL_DIR=""; return 0; }
  # Cancel jobs first, while slurmctld and slurmd can still end their steps cleanly.
  if _slurm_local_alive slurmctld; then
    scancel --quiet --partition=debug 2>/dev/null || true
    for i in $(seq 1 20); do
      [ -z "$(squeue -h -o %i 2>/dev/null)" ] && break
      sleep 0.25
    done
  fi
  # A step outlives its job's leaving the queue by a moment; wait for it (up to 5 s) so that
  # no slurmstepd, not even a zombie not yet reaped by init, is left once this returns.
  mapfile -t strays < <(_slurm_local_strays)
  if [ ${#strays[@]} -gt 0 ] && ! _slurm_local_wait_gone 20 "${strays[@]}"; then
    kill -KILL "${strays[@]}" 2>/dev/null || true
    _slurm_local_wait_gone 20 "${strays[@]}" || true
  fi
  for name in slurmd slurmctld munged; do
    _slurm_local_alive "$name" || continue
    pid="$(cat "$d/run/$name.pid")"
    kill -TERM "$pid" 2>/dev/null || true
    _slurm_local_wait_exit 40 "$pid" || kill -KILL "$pid" 2>/dev/null || true
    wait "$pid" 2>/dev/null || true   # reap it: it is our child when started from this shell
  done
  # Anything a dying slurmd started at the last moment.
  mapfile -t strays < <(_slurm_local_strays)
  [ ${#strays[@]} -eq 0 ] || kill -KILL "${strays[@]}" 2>/dev/null || true
  # A finished slurmstepd is an orphan zombie until init reaps it, which some inits (containers,
  # micro-VMs) do lazily; give that up to 2 s so `pgrep slurm` after a test comes back empty.
  # Zombies carry no environment, so these may be another cluster's; waiting costs nothing.
  mapfile -t strays < <(ps -eo pid=,stat=,comm= | awk '$2 ~ /^Z/ && $3 ~ /^slurm/ { print $1 }')
  [ ${#strays[@]} -eq 0 ] || _slurm_local_wait_gone 8 "${strays[@]}" || true
  if [ "${SLURM_LOCAL_KEEP:-0}" = 1 ]; then
    echo "slurm_local: kept $d" >&2
  else
    rm -rf "$d"
  fi
  SLURM_LOCAL_DIR=""
  if [ "$_slurm_local_old_conf" = __unset__ ]; then unset SLURM_CONF; else export SLURM_CONF="$_slurm_local_old_conf"; fi
  return 0
}

# slurm_local_wait_job JOBID TIMEOUT_SECONDS: wait until the job, every array task included, has
# left the queue (no pending, running or completing part). 1 on timeout or if slurmctld is gone.
slurm_local_wait_job() {
  local id="$1" timeout="$2" start out
  start=$SECONDS
  while :; do
    # Without -t squeue lists only pending, running and completing jobs; once the job has been
    # purged it answers "Invalid job id", which also means it is done.
    if out="$(squeue -h -j "$id" -o %T 2>&1)"; then
      [ -z "$out" ] && return 0
    elif grep -qi 'invalid job id' <<<"$out"; then
      return 0
    elif ! _slurm_local_alive slurmctld; then
      echo "slurm_local: slurmctld is gone while waiting for job $id: $out" >&2; return 1
    fi
    if [ $((SECONDS - start)) -ge "$timeout" ]; then
      echo "slurm_local: job $id still queued after $timeout s: $(squeue -h -j "$id" -o '%i %T %R' 2>&1 | tr '\n' ';')" >&2
      return 1
    fi
    sleep 0.5
  done
}
