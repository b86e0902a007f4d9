#!/usr/bin/env bash
# -----------------------------------------------------------------------------
# local_slurm.sh - bring up / tear down a throw-away, single-node Slurm cluster
#
# Purpose
#   Tests that need a *real* Slurm (sbatch, job arrays, dependencies, scancel)
#   call this script to get a private cluster made of Debian 12's stock daemons
#   (slurmctld + slurmd, authenticated by munged).  No systemd is needed and
#   nothing under /etc/slurm is written: every file of the cluster (config,
#   controller state, slurmd spool, logs, pid files) lives inside one folder.
#
# Usage
#   local_slurm.sh start DIR   start the cluster in DIR (created if missing);
#                              on success prints ONE line on stdout:
#                                  export SLURM_CONF=DIR/slurm.conf
#                              meant for:  eval "$(local_slurm.sh start DIR)"
#   local_slurm.sh stop DIR    stop what "start DIR" started; idempotent
#   local_slurm.sh -h|--help   show this help
#
# Exit status of "start"
#   0   cluster up, node idle, export line printed
#   77  Slurm cannot run on this machine at all (binaries missing, not root,
#       no munge key, ...); stderr then carries exactly one line that begins
#       with "local_slurm: cannot start Slurm here:" - callers map 77 to SKIP
#   1   anything else (a daemon died, the node never became idle, ...); the
#       tails of the daemon logs are printed on stderr and whatever had been
#       started is stopped again
#   2   usage error
#
# Requirements
#   Debian 12:  apt-get install --no-install-recommends slurm-wlm munge
#   (pulls slurmctld, slurmd, slurm-client, slurm-wlm-basic-plugins, munge,
#   libmunge2, liblua5.1-0).  Must run as root: slurmd has to switch to the
#   job owner's uid, and munged has to be started as user "munge".
#
# Design notes
#   * munged: one machine-wide daemon on its default socket
#     (/run/munge/munge.socket.2), because that is where both Slurm's
#     auth/munge plugin and the munge/unmunge tools look.  If one already
#     answers "munge -n | unmunge" it is reused; a munged that this script
#     did not launch is never stopped.  Otherwise we start it (as user
#     munge) and remember that in DIR/munged.started and in
#     /run/local_slurm/munged.pid.  Several clusters of this script may
#     share that munged; "stop" takes it down only when no slurmctld/slurmd
#     at all is left on the machine, i.e. the last cluster out stops it.
#   * Starts and stops take a machine-wide lock (/run/local_slurm/lock), so
#     parallel starts do not race for munged or for the same ports.
#   * Ports: SlurmctldPort/SlurmdPort default to 16817/16818 (not Slurm's
#     6817/6818), moved upward by steps of 2 while either one is already
#     listening, so a real Slurm on the host - or a second local cluster -
#     is not disturbed.  LOCAL_SLURM_PORT overrides the first candidate.
#   * The node is addressed as 127.0.0.1 so a hostname that does not resolve
#     does not matter; the node *name* is "hostname -s", which is also what
#     slurmctld insists on for SlurmctldHost.
#   * All daemons get stdin/stdout/stderr redirected, so that a caller
#     using $(...) is not kept waiting on an inherited pipe, and run under
#     setsid, away from the caller's process group.  They also carry the
#     environment marker LOCAL_SLURM_DIR=DIR, which lets "stop" find
#     leftover slurmstepd processes (and their job processes) of this
#     cluster only.
#   * Every wait is bounded (LOCAL_SLURM_TIMEOUT seconds, default 30, for the
#     node to become idle; about 10 s per daemon on stop, then SIGKILL).
#   * There is no slurmdbd, so sacct does not work.  Finished jobs stay
#     visible in "scontrol show job" / "squeue -t all" for MinJobAge (300 s)
#     and are also appended to DIR/log/jobcomp.txt (jobcomp/filetxt).
# -----------------------------------------------------------------------------
set -euo pipefail

# Daemons live in /usr/sbin, which a non-login root shell may lack in PATH.
PATH="$PATH:/usr/sbin:/sbin:/usr/bin:/bin"

readonly SKIP_RC=77
readonly IDLE_TIMEOUT="${LOCAL_SLURM_TIMEOUT:-30}"
readonly STOP_TIMEOUT=10
readonly MUNGE_KEY=/etc/munge/munge.key
readonly MUNGE_RUNDIR=/run/munge
readonly MUNGE_PIDFILE=/run/munge/munged.pid
# Machine-wide bookkeeping shared by all clusters of this script (root-only).
readonly SHARED_DIR=/run/local_slurm
readonly LOCK_FILE=$SHARED_DIR/lock        # serialises start/stop
readonly OUR_MUNGED=$SHARED_DIR/munged.pid # a munged launched by this script
LOCKED=""

say()  { printf 'local_slurm: %s\n' "$*" >&2; }
fail() { say "error: $*"; exit 1; }
skip() { printf 'local_slurm: cannot start Slurm here: %s\n' "$*" >&2; exit "$SKIP_RC"; }

usage() {
    cat <<'EOF'
Usage: local_slurm.sh start DIR | stop DIR | -h | --help

  start DIR  start a private single-node Slurm cluster (munged, slurmctld,
             slurmd) whose config, state, spool, logs and pid files all live
             in DIR; print "export SLURM_CONF=DIR/slurm.conf" on stdout.
             Exit 0 ok, 77 Slurm cannot run here (skip), 1 other failure.
  stop DIR   stop the daemons started by "start DIR" (munged only if that
             start launched it); safe to run repeatedly, always exits 0.

Environment: LOCAL_SLURM_TIMEOUT  seconds to wait for the node to be idle (30)
             LOCAL_SLURM_PORT     first SlurmctldPort to try (16817)
EOF
}

# ----------------------------------------------------------------- helpers ---

# pid_is PID NAME: true if PID is alive and its command name is NAME (guards
# against pid files pointing at a recycled pid).  A zombie counts as dead:
# daemons are reparented to pid 1, which may reap them only much later (seen
# in containers), and /proc still shows the old name meanwhile.
pid_is() {
    local pid=$1 name=$2 line comm state
    [[ $pid =~ ^[0-9]+$ ]] || return 1
    read -r line 2>/dev/null <"/proc/$pid/stat" || return 1
    comm=${line#*(}
    comm=${comm%)*}
    state=${line##*) }
    state=${state%% *}
    [[ $comm == "$name" && $state != Z && $state != X ]]
}

# read_pid FILE: print the pid stored in FILE (empty if none).
read_pid() {
    local f=$1 pid=""
    if [[ -r $f ]]; then read -r pid 2>/dev/null <"$f" || true; fi
    printf '%s' "${pid//[^0-9]/}"
}

# daemon_pid DIR NAME: pid of our slurmctld/slurmd if it is running.
daemon_pid() {
    local pid
    pid=$(read_pid "$1/run/$2.pid")
    pid_is "$pid" "$2" && printf '%s' "$pid"
}

# stop_pid PID NAME: SIGTERM, wait up to STOP_TIMEOUT s, then SIGKILL.
stop_pid() {
    local pid=$1 name=$2 i
    pid_is "$pid" "$name" || return 0
    kill -TERM "$pid" 2>/dev/null || true
    for ((i = 0; i < STOP_TIMEOUT * 10; i++)); do
        pid_is "$pid" "$name" || return 0
        sleep 0.1
    done
    say "$name (pid $pid) ignored SIGTERM for ${STOP_TIMEOUT}s, sending SIGKILL"
    kill -KILL "$pid" 2>/dev/null || true
    for ((i = 0; i < 50; i++)); do
        pid_is "$pid" "$name" || return 0
        sleep 0.1
    done
    say "warning: $name (pid $pid) still alive after SIGKILL"
}

munge_works() {
    command -v munge >/dev/null && command -v unmunge >/dev/null || return 1
    timeout 5 munge -n 2>/dev/null | timeout 5 unmunge >/dev/null 2>&1
}

# port_busy PORT: true if something listens on TCP PORT (IPv4 or IPv6).
port_busy() {
    local hex f
    hex=$(printf '%04X' "$1")
    for f in /proc/net/tcp /proc/net/tcp6; do
        [[ -r $f ]] || continue
        # field 2 = local "addr:port" (hex), field 4 = state, 0A = LISTEN
        if awk -v p=":$hex" 'NR > 1 && $4 == "0A" && substr($2, length($2) - 4) == p { found = 1 }
                             END { exit !found }' "$f"; then
            return 0
        fi
    done
    # Fallback when /proc/net is not readable: try to connect.
    if [[ ! -r /proc/net/tcp ]]; then
        timeout 1 bash -c "exec 3<>/dev/tcp/127.0.0.1/$1" 2>/dev/null && return 0
    fi
    return 1
}

# pick_ports: print "CTLD_PORT SLURMD_PORT", two free adjacent ports.
pick_ports() {
    local base=${LOCAL_SLURM_PORT:-16817} i p
    [[ $base =~ ^[0-9]+$ ]] || fail "LOCAL_SLURM_PORT must be a number"
    for ((i = 0; i < 100; i++)); do
        p=$((base + 2 * i))
        ((p + 1 < 65536)) || break
        if ! port_busy "$p" && ! port_busy $((p + 1)); then
            printf '%s %s\n' "$p" $((p + 1))
            return 0
        fi
    done
    fail "no two free adjacent TCP ports found from $base upward"
}

# launch LOG CMD...: run a (self-daemonising) command detached from the
# caller: own session, no inherited terminal/pipes, output appended to LOG.
launch() {
    local log=$1
    shift
    # The command's foreground part only forks the daemon and returns, so
    # the timeout is a mere safety net against a hang.
    timeout 60 setsid -w "$@" </dev/null >>"$log" 2>&1 9>&-
}

# show_logs DIR: print the tail of every log of the cluster on stderr.
show_logs() {
    local d=$1 f
    for f in "$d"/log/*.log "$d"/log/*.out /var/log/munge/munged.log; do
        [[ -s $f ]] || continue
        printf '\n----- last lines of %s -----\n' "$f" >&2
        tail -n 25 "$f" >&2 || true
    done
    printf '%s\n' '-----' >&2
}

# proc_table: one line "PID PPID COMM" per process, read straight from /proc
# (procps may be missing in minimal images).  COMM is the kernel's name,
# truncated to 15 characters, which covers slurmctld/slurmd/slurmstepd/munged.
proc_table() {
    local f line pid ppid comm rest
    for f in /proc/[0-9]*/stat; do
        read -r line 2>/dev/null <"$f" || continue
        pid=${line%% *}
        comm=${line#*(}
        comm=${comm%)*}
        rest=${line##*) }
        [[ ${rest%% *} == [ZX] ]] && continue # zombies are dead already
        ppid=${rest#* }
        ppid=${ppid%% *}
        printf '%s %s %s\n' "$pid" "$ppid" "${comm// /_}"
    done
}

# pids_named NAME...: pids of all processes whose command name is one of NAMEs.
pids_named() {
    local pid ppid comm n
    while read -r pid ppid comm; do
        for n in "$@"; do
            [[ $comm == "$n" ]] && printf '%s\n' "$pid"
        done
    done < <(proc_table)
}

# marked_pids DIR: pids carrying LOCAL_SLURM_DIR=DIR in their environment,
# plus all their descendants; never this script or its ancestors.
marked_pids() {
    local d=$1 p pp comm env_file
    local -A keep=() skip_pid=() children=() ppid_of=()
    local -a roots=() queue=()
    while read -r p pp comm; do
        children[$pp]+="$p "
        ppid_of[$p]=$pp
    done < <(proc_table)
    # This shell and its ancestors must never be hit.
    p=$$
    while [[ -n $p && $p != 0 && -z ${skip_pid[$p]:-} ]]; do
        skip_pid[$p]=1
        p=${ppid_of[$p]:-}
    done
    # One grep over all environments (NUL-separated entries, exact match).
    while read -r env_file; do
        p=${env_file#/proc/}
        p=${p%/environ}
        [[ -n ${skip_pid[$p]:-} ]] || roots+=("$p")
    done < <(grep -lzxF "LOCAL_SLURM_DIR=$d" /proc/[0-9]*/environ 2>/dev/null || true)
    ((${#roots[@]})) || return 0
    queue=("${roots[@]}")
    while ((${#queue[@]})); do
        p=${queue[0]}
        queue=("${queue[@]:1}")
        [[ -n ${keep[$p]:-} || -n ${skip_pid[$p]:-} ]] && continue
        keep[$p]=1
        # shellcheck disable=SC2206
        queue+=(${children[$p]:-})
    done
    printf '%s\n' "${!keep[@]}"
}

# take_lock SECONDS: serialise with other starts/stops of this script on the
# machine (munged start/stop decisions and port choice race otherwise).
# Re-entrant; on timeout go on unlocked rather than hang or fail.
take_lock() {
    [[ -n $LOCKED ]] && return 0
    mkdir -p "$SHARED_DIR" 2>/dev/null || return 0
    exec 9>>"$LOCK_FILE" || return 0
    if flock -w "$1" 9; then
        LOCKED=1
    else
        say "warning: $LOCK_FILE still locked after $1 s, going on without it"
    fi
}

# ------------------------------------------------------------------- stop ---

do_stop() {
    local d=$1 pid ids i others
    [[ -d $d ]] || return 0
    export SLURM_CONF="$d/slurm.conf"
    take_lock 60

    # 1. Cancel whatever is still queued or running, so slurmstepd can clean
    #    up its job processes itself (bounded, best effort).
    if [[ -n $(daemon_pid "$d" slurmctld || true) && -r $SLURM_CONF ]]; then
        ids=$(timeout 5 squeue -h -o '%i' 2>/dev/null || true)
        if [[ -n $ids ]]; then
            # shellcheck disable=SC2086
            timeout 10 scancel $ids >/dev/null 2>&1 || true
            for ((i = 0; i < STOP_TIMEOUT * 2; i++)); do
                [[ -z $(timeout 5 squeue -h -t pending,running,suspended,completing -o '%i' 2>/dev/null) ]] && break
                sleep 0.5
            done
        fi
    fi

    # 2. The daemons, compute side first.
    pid=$(daemon_pid "$d" slurmd || true)
    [[ -n $pid ]] && stop_pid "$pid" slurmd
    pid=$(daemon_pid "$d" slurmctld || true)
    [[ -n $pid ]] && stop_pid "$pid" slurmctld

    # 3. Anything of this cluster still around (stray slurmstepd, job
    #    processes under it, a daemon whose pid file got lost): SIGKILL.
    local -a left=()
    mapfile -t left < <(marked_pids "$d" || true)
    if ((${#left[@]})); then
        say "killing leftover processes of $d: ${left[*]}"
        kill -KILL "${left[@]}" 2>/dev/null || true
    fi

    # 4. munged, only if it is one this script launched (for this DIR or
    #    for another cluster of this script that DIR shared it with), and
    #    only once no Slurm daemon at all is left that may still need it:
    #    the last cluster to stop takes it down.
    pid=$(read_pid "$d/munged.started")
    if [[ -n $pid ]]; then
        others=$(pids_named slurmctld slurmd || true)
        if ! pid_is "$pid" munged; then
            : # already gone
        elif [[ $pid != "$(read_pid "$OUR_MUNGED")" ]]; then
            say "leaving munged (pid $pid) running: not launched by this script"
        elif [[ -n $others ]]; then
            say "leaving munged (pid $pid) running for other Slurm daemons (pids: ${others//$'\n'/ })"
        else
            stop_pid "$pid" munged
            rm -f "$OUR_MUNGED"
        fi
        rm -f "$d/munged.started"
    fi
    rm -f "$d/run/slurmctld.pid" "$d/run/slurmd.pid"
    return 0
}

# ------------------------------------------------------------------ start ---

# Things whose absence means "Slurm cannot run here" -> exit 77.
check_prerequisites() {
    local b
    [[ $(id -u) -eq 0 ]] || skip "must run as root (slurmd and munged need it)"
    for b in slurmctld slurmd sinfo squeue scontrol scancel sbatch munged munge unmunge \
        setsid runuser flock timeout awk; do
        command -v "$b" >/dev/null 2>&1 ||
            skip "'$b' not found (apt-get install --no-install-recommends slurm-wlm munge)"
    done
    id munge >/dev/null 2>&1 || skip "system user 'munge' does not exist (munge package incomplete)"
    [[ -f $MUNGE_KEY ]] || skip "munge key $MUNGE_KEY is missing"
}

# ensure_munged DIR: reuse a working munged or start one as user munge.
# DIR/munged.started gets the munged pid whenever that munged was launched by
# this script (now, or by an earlier start of another cluster); a munged that
# was there before (a real installation's) is never recorded, never stopped.
ensure_munged() {
    local d=$1 i pid force=()
    rm -f "$d/munged.started"
    if munge_works; then
        pid=$(read_pid "$OUR_MUNGED")
        if pid_is "$pid" munged; then
            say "reusing munged (pid $pid) started by another local_slurm cluster"
            printf '%s\n' "$pid" >"$d/munged.started"
        else
            rm -f "$OUR_MUNGED"
            say "reusing the munged already running (will not stop it)"
        fi
        return 0
    fi
    # munged is picky: its directories must belong to munge and not be
    # writable by others; /run/munge vanishes on reboot (systemd would make
    # it through RuntimeDirectory=).
    install -d -o munge -g munge -m 0755 "$MUNGE_RUNDIR"
    install -d -o munge -g munge -m 0700 /var/log/munge
    install -d -o munge -g munge -m 0711 /var/lib/munge
    # No munged process at all: a socket/lock left behind by a crashed one
    # is stale, so let munged take it over (--force).
    [[ -n $(pids_named munged || true) ]] || force=(--force)
    say "starting munged"
    if ! launch "$d/log/munged.out" runuser -u munge -- munged "${force[@]}"; then
        # Someone outside this script may have started one meanwhile.
        munge_works && { say "another munged came up meanwhile, reusing it"; return 0; }
        show_logs "$d"
        fail "munged did not start"
    fi
    for ((i = 0; i < 100; i++)); do
        munge_works && break
        sleep 0.1
    done
    pid=$(read_pid "$MUNGE_PIDFILE")
    if ! munge_works; then
        show_logs "$d"
        pid_is "$pid" munged && stop_pid "$pid" munged # ours, and useless
        fail "munged started but 'munge -n | unmunge' fails"
    fi
    pid_is "$pid" munged || pid=$(pids_named munged | head -n1 || true)
    if [[ -n $pid ]]; then
        printf '%s\n' "$pid" >"$d/munged.started"
        printf '%s\n' "$pid" >"$OUR_MUNGED"
    fi
    say "munged running (pid ${pid:-unknown})"
}

write_conf() {
    local d=$1 host=$2 cport=$3 dport=$4 cpus mem_kb mem_mb
    cpus=$(nproc)
    mem_kb=$(awk '/^MemTotal:/ { print $2 }' /proc/meminfo)
    mem_mb=$((mem_kb * 90 / 100 / 1024)) # a margin below what slurmd finds
    ((mem_mb >= 1)) || mem_mb=1
    cat >"$d/slurm.conf" <<EOF
# Generated by local_slurm.sh for a private, single-node test cluster.
ClusterName=localslurm
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$cport
SlurmdPort=$dport
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
MpiDefault=none
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/filetxt
JobCompLoc=$d/log/jobcomp.txt
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
# Use the node description below even if slurmd detects something else.
SlurmdParameters=config_overrides
MinJobAge=300
KillWait=5
InactiveLimit=0
MailProg=/bin/true
StateSaveLocation=$d/state
SlurmdSpoolDir=$d/spool
SlurmctldPidFile=$d/run/slurmctld.pid
SlurmdPidFile=$d/run/slurmd.pid
SlurmctldLogFile=$d/log/slurmctld.log
SlurmdLogFile=$d/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
NodeName=$host NodeAddr=127.0.0.1 NodeHostname=$host CPUs=$cpus RealMemory=$mem_mb State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
}

# node_state HOST: state of the node as sinfo reports it ("idle", "down*", ...).
node_state() {
    timeout 5 sinfo -h -N -n "$1" -o '%T' 2>/dev/null | head -n1 || true
}

print_export() {
    printf 'export SLURM_CONF=%q\n' "$1/slurm.conf"
}

do_start() {
    local d=$1 host cport dport pid i state ctld_pid slurmd_pid

    check_prerequisites
    host=$(hostname -s 2>/dev/null || true)
    [[ -n $host ]] || host=$(uname -n)
    host=${host%%.*}
    [[ $host =~ ^[A-Za-z0-9_-]+$ ]] || skip "unusable host name '$host'"

    mkdir -p "$d" || fail "cannot create $d"
    d=$(cd "$d" && pwd -P)
    [[ $d =~ ^[A-Za-z0-9_./+@:-]+$ ]] ||
        fail "DIR '$d' contains characters slurm.conf cannot take (spaces, ...)"
    export SLURM_CONF="$d/slurm.conf"

    # Already running from an earlier "start DIR"?  Then just hand it out.
    if [[ -n $(daemon_pid "$d" slurmctld || true) && -n $(daemon_pid "$d" slurmd || true) ]]; then
        state=$(node_state "$host")
        if [[ $state == idle || $state == mixed || $state == allocated ]]; then
            say "cluster in $d already running (node $state)"
            print_export "$d"
            return 0
        fi
    fi
    # Hold the machine-wide lock for the whole start: munged and the ports
    # are shared with other clusters of this script started in parallel.
    take_lock $((IDLE_TIMEOUT + 60))
    do_stop "$d" # leftovers of a half-started or crashed earlier run

    mkdir -p "$d/state" "$d/spool" "$d/log" "$d/run"
    rm -rf "${d:?}/state/"* "${d:?}/spool/"* # always a fresh cluster
    rm -f "$d/log/"*

    ensure_munged "$d"

    # From here on, any failure must not leave daemons behind.
    # (trap on ERR is not needed: every failure path goes through failed())
    failed() {
        say "error: $*"
        show_logs "$d"
        timeout 5 scontrol show node "$host" >&2 2>/dev/null || true
        do_stop "$d"
        exit 1
    }

    # (Still under the lock until our daemons have bound their ports; the
    # lock's fd 9 is closed for the daemons in launch().)
    cport="" dport=""
    read -r cport dport < <(pick_ports) || true
    [[ -n $cport && -n $dport ]] || failed "could not choose TCP ports"
    write_conf "$d" "$host" "$cport" "$dport"
    say "node $host, ports $cport/$dport, config $d/slurm.conf"

    # -c: ignore any saved state, start with an empty job table.
    launch "$d/log/slurmctld.out" env LOCAL_SLURM_DIR="$d" SLURM_CONF="$d/slurm.conf" \
        slurmctld -c -f "$d/slurm.conf" || failed "slurmctld exited with status $?"
    ctld_pid=""
    for ((i = 0; i < 100; i++)); do
        ctld_pid=$(daemon_pid "$d" slurmctld || true)
        [[ -n $ctld_pid ]] && timeout 5 scontrol ping 2>/dev/null | grep -q 'is UP' && break
        sleep 0.2
    done
    [[ -n $ctld_pid ]] || failed "slurmctld did not stay up"
    timeout 5 scontrol ping 2>/dev/null | grep -q 'is UP' ||
        failed "slurmctld (pid $ctld_pid) does not answer 'scontrol ping'"

    launch "$d/log/slurmd.out" env LOCAL_SLURM_DIR="$d" SLURM_CONF="$d/slurm.conf" \
        slurmd -f "$d/slurm.conf" -N "$host" || failed "slurmd exited with status $?"

    # Wait until the node registered and is idle.  slurmd writes its pid
    # file shortly after forking, so "no pid" only counts as death after a
    # few seconds, or once a pid had been seen.
    local t0=$SECONDS seen_slurmd=""
    local deadline=$((SECONDS + IDLE_TIMEOUT))
    state=""
    while ((SECONDS < deadline)); do
        ctld_pid=$(daemon_pid "$d" slurmctld || true)
        slurmd_pid=$(daemon_pid "$d" slurmd || true)
        [[ -n $ctld_pid ]] || failed "slurmctld died during start-up"
        if [[ -n $slurmd_pid ]]; then
            seen_slurmd=1
        elif [[ -n $seen_slurmd ]] || ((SECONDS - t0 > 5)); then
            failed "slurmd died during start-up"
        fi
        state=$(node_state "$host")
        [[ $state == idle && -n $slurmd_pid ]] && break
        sleep 0.5
    done
    [[ $state == idle ]] || failed "node $host not idle after ${IDLE_TIMEOUT}s (state: '${state:-none}')"
    if [[ -n $LOCKED ]]; then
        flock -u 9 || true
        exec 9>&-
        LOCKED=""
    fi

    say "cluster up in $d after ${SECONDS}s (slurmctld $ctld_pid, slurmd $slurmd_pid)"
    print_export "$d"
}

# ------------------------------------------------------------------- main ---

main() {
    case "${1:-}" in
    -h | --help)
        usage
        return 0
        ;;
    start | stop)
        [[ $# -eq 2 && -n $2 ]] || { usage >&2; return 2; }
        [[ $IDLE_TIMEOUT =~ ^[0-9]+$ ]] ||
            { say "error: LOCAL_SLURM_TIMEOUT must be a number of seconds"; return 2; }
        ;;
    *)
        usage >&2
        return 2
        ;;
    esac
    if [[ $1 == start ]]; then
        do_start "$2"
    else
        # stop never fails: the directory may be gone or nothing may run.
        local d=$2
        if [[ -d $d ]]; then
            d=$(cd "$d" && pwd -P) || return 0
            do_stop "$d" || true
        fi
        return 0
    fi
}

main "$@"
