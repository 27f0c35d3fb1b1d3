#!/usr/bin/env bash
# A single-node SLURM on this machine for the workflow's cluster test: munge, MariaDB with
# slurmdbd (the accounting sacct reads, which Snakemake's SLURM plugin polls), slurmctld and
# slurmd, all on localhost, one partition "main" with this machine's cores and memory.
#   scripts/slurm_local.sh start    # installs the Debian packages if missing; exit 3 when SLURM cannot be started here
#   scripts/slurm_local.sh stop
# Needs root (the daemons run as root; the configuration goes to /etc/slurm). Everything it
# writes besides /etc is under /var/tmp/msk-slurm.
set -euo pipefail
cmd="${1:-start}"
state=/var/tmp/msk-slurm
conf=/etc/slurm
host="$(hostname -s)"
say() { echo "slurm_local: $*" >&2; }
cannot() { say "cannot start SLURM here: $*"; exit 3; }

stop() {
  for p in slurmd slurmctld slurmdbd; do
    [ -f "$state/$p.pid" ] && kill "$(cat "$state/$p.pid")" 2>/dev/null || true
    pkill -x "$p" 2>/dev/null || true
  done
  service mariadb stop >/dev/null 2>&1 || true
  service munge stop >/dev/null 2>&1 || true
}

if [ "$cmd" = stop ]; then stop; say "stopped"; exit 0; fi
[ "$cmd" = start ] || { echo "usage: scripts/slurm_local.sh start|stop" >&2; exit 2; }
[ "$(id -u)" -eq 0 ] || cannot "not root"
missing=()
for p in slurmctld slurmd slurm-client slurmdbd munge mariadb-server; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  say "installing ${missing[*]}"
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null || cannot "apt-get install failed"
fi
stop
mkdir -p "$state"/{spool,ctld,log} "$conf"
cpus="$(nproc)"
mem="$(awk '/MemTotal/ {print int($2 / 1024 * 0.8)}' /proc/meminfo)"

# munge: a key of our own if there is none.
if [ ! -s /etc/munge/munge.key ]; then
  dd if=/dev/urandom bs=1 count=1024 of=/etc/munge/munge.key 2>/dev/null
  chown munge:munge /etc/munge/munge.key
  chmod 400 /etc/munge/munge.key
fi
service munge start >/dev/null 2>&1 || cannot "munged did not start"

# MariaDB and the accounting database.
service mariadb start >/dev/null 2>&1 || cannot "MariaDB did not start"
mysql -u root <<'SQL' || cannot "could not create the accounting database"
CREATE DATABASE IF NOT EXISTS slurm_acct_db;
CREATE USER IF NOT EXISTS 'slurm'@'localhost' IDENTIFIED BY 'msk-slurm';
GRANT ALL ON slurm_acct_db.* TO 'slurm'@'localhost';
FLUSH PRIVILEGES;
SQL

cat > "$conf/slurmdbd.conf" <<CONF
AuthType=auth/munge
DbdHost=localhost
SlurmUser=root
StorageType=accounting_storage/mysql
StorageHost=localhost
StorageUser=slurm
StoragePass=msk-slurm
StorageLoc=slurm_acct_db
LogFile=$state/log/slurmdbd.log
PidFile=$state/slurmdbd.pid
CONF
chmod 600 "$conf/slurmdbd.conf"

cat > "$conf/slurm.conf" <<CONF
ClusterName=msk
SlurmctldHost=$host
SlurmUser=root
AuthType=auth/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
AccountingStorageType=accounting_storage/slurmdbd
AccountingStorageHost=localhost
StateSaveLocation=$state/ctld
SlurmdSpoolDir=$state/spool
SlurmctldPidFile=$state/slurmctld.pid
SlurmdPidFile=$state/slurmd.pid
SlurmctldLogFile=$state/log/slurmctld.log
SlurmdLogFile=$state/log/slurmd.log
ReturnToService=2
MinJobAge=600
SchedulerType=sched/backfill
NodeName=$host CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=main Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF

slurmdbd || cannot "slurmdbd did not start (see $state/log/slurmdbd.log)"
for _ in $(seq 1 30); do sacctmgr -n list cluster >/dev/null 2>&1 && break; sleep 1; done
sacctmgr -i add cluster msk >/dev/null 2>&1 || true
sacctmgr -i add account msk Cluster=msk Description=msk Organization=msk >/dev/null 2>&1 || true
sacctmgr -i add user root Account=msk Cluster=msk >/dev/null 2>&1 || true
slurmctld || cannot "slurmctld did not start (see $state/log/slurmctld.log)"
slurmd || cannot "slurmd did not start (see $state/log/slurmd.log)"
for _ in $(seq 1 60); do
  if sinfo -h -o %T 2>/dev/null | grep -q idle; then
    say "up: partition main on $host ($cpus CPUs, $mem MB), accounting through slurmdbd"
    exit 0
  fi
  scontrol update nodename="$host" state=resume >/dev/null 2>&1 || true
  sleep 1
done
cannot "the node did not come up (sinfo: $(sinfo -h 2>&1 | head -1))"
