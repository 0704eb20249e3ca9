"""A real single-node Slurm cluster in a temporary folder, for tests: munged,
slurmctld and slurmd from Debian's munge and slurm-wlm, with their key,
configuration, state, logs, pid files and socket in the folder and their
ports on loopback. start() raises ClusterUnavailable naming the daemon that
did not come up and why; stop() ends every daemon it started (also after a
failure), first cancelling any job still queued."""
import os
import shutil
import signal
import socket
import subprocess
import tempfile
import time


class ClusterUnavailable(Exception):
    pass


def free_port():
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def alive(pid):
    """A process that is still running (a zombie waiting for its parent is not)."""
    try:
        with open(f"/proc/{pid}/stat") as f:
            return f.read().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


def tail(path, lines=8):
    try:
        with open(path, errors="replace") as f:
            return "".join(f.readlines()[-lines:]).strip()
    except OSError as e:
        return f"(no log: {e})"


class Cluster:
    NODE = "cadmustest"

    def __init__(self):
        # A short path: the munge socket's name must fit a sockaddr_un.
        self.dir = tempfile.mkdtemp(prefix="cadmus-slurm-", dir="/tmp")
        # munged refuses a socket in a folder others cannot search.
        os.chmod(self.dir, 0o755)
        self.controller_started = False
        self.pid_files = []
        self.env = dict(os.environ, SLURM_CONF=os.path.join(self.dir, "slurm.conf"))

    def path(self, *parts):
        return os.path.join(self.dir, *parts)

    def config(self, ctl_port, node_port, timeout=10):
        d = self.dir
        host = socket.gethostname()
        cpus = os.cpu_count() or 1
        return f"""ClusterName=cadmustest
SlurmctldHost={host}(127.0.0.1)
SlurmctldPort={ctl_port}
SlurmdPort={node_port}
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket={d}/munge/munge.socket
CredType=cred/munge
MessageTimeout={timeout}
StateSaveLocation={d}/state
SlurmdSpoolDir={d}/spool
SlurmctldPidFile={d}/slurmctld.pid
SlurmdPidFile={d}/slurmd.pid
SlurmctldLogFile={d}/log/slurmctld.log
SlurmdLogFile={d}/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SwitchType=switch/none
MpiDefault=none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
ReturnToService=2
JobCompType=jobcomp/none
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
MailProg=/bin/true
PlugStackConfig={d}/plugstack.conf
NodeName={self.NODE} NodeAddr=127.0.0.1 NodeHostname={host} CPUs={cpus} State=UNKNOWN
PartitionName=test Nodes={self.NODE} Default=YES MaxTime=INFINITE State=UP
"""

    def _wait(self, what, ok, seconds):
        for _ in range(int(seconds * 10)):
            if ok():
                return True
            time.sleep(0.1)
        return False

    def _start_munged(self):
        m = self.path("munge")
        os.makedirs(m)
        os.chmod(m, 0o755)
        key = os.path.join(m, "munge.key")
        r = subprocess.run(["mungekey", "--create", "--keyfile", key], capture_output=True, text=True)
        if r.returncode != 0:
            raise ClusterUnavailable(f"munged: mungekey could not make a key: {r.stderr.strip()}")
        pid = os.path.join(m, "munged.pid")
        self.pid_files.append(pid)
        r = subprocess.run(["munged", f"--socket={m}/munge.socket", f"--key-file={key}", f"--pid-file={pid}",
                            f"--log-file={m}/munged.log", f"--seed-file={m}/munged.seed"],
                           capture_output=True, text=True, timeout=60)
        if r.returncode != 0 or not self._wait("munged", lambda: os.path.exists(f"{m}/munge.socket"), 10):
            raise ClusterUnavailable(f"munged did not start (status {r.returncode}): {r.stderr.strip()} "
                                     f"{tail(m + '/munged.log')}")

    def start(self):
        for tool in ("munged", "mungekey", "slurmctld", "slurmd", "sbatch", "squeue", "sinfo", "scancel"):
            if shutil.which(tool) is None:
                raise ClusterUnavailable(f"{tool} is not installed (tools/setup.sh installs slurm-wlm and munge)")
        if os.geteuid() != 0:
            raise ClusterUnavailable("slurmd needs root to start jobs as their user; this test runs as "
                                     f"uid {os.geteuid()}")
        for sub in ("state", "spool", "log"):
            os.makedirs(self.path(sub))
        open(self.path("plugstack.conf"), "w").close()
        with open(self.path("slurm.conf"), "w") as f:
            f.write(self.config(free_port(), free_port()))
        self._start_munged()
        for daemon, args, pid in (("slurmctld", ["slurmctld", "-i"], "slurmctld.pid"),
                                  ("slurmd", ["slurmd", "-N", self.NODE], "slurmd.pid")):
            self.pid_files.append(self.path(pid))
            r = subprocess.run(args, capture_output=True, text=True, env=self.env, timeout=60)
            self.controller_started = True
            if r.returncode != 0 or not self._wait(daemon, lambda: os.path.exists(self.path(pid)), 15):
                raise ClusterUnavailable(f"{daemon} did not start (status {r.returncode}): {r.stderr.strip()} "
                                         f"{tail(self.path('log', daemon + '.log'))}")
        if not self._wait("node", self._idle, 30):
            raise ClusterUnavailable("slurmd did not register its node with slurmctld within 30 s: "
                                     f"sinfo says {self._sinfo()!r}; slurmd: {tail(self.path('log', 'slurmd.log'))} "
                                     f"slurmctld: {tail(self.path('log', 'slurmctld.log'))}")

    def _sinfo(self):
        r = subprocess.run(["sinfo", "--noheader", "--format=%T"], capture_output=True, text=True, env=self.env,
                           timeout=60)
        return (r.stdout + r.stderr).strip()

    def _idle(self):
        return self._sinfo() == "idle"

    def queue_empty(self):
        r = subprocess.run(["squeue", "--noheader"], capture_output=True, text=True, env=self.env, timeout=60)
        return r.returncode == 0 and r.stdout.strip() == ""

    def stop(self):
        if self.controller_started:
            try:
                subprocess.run(["scancel", "--full", "--user=root"], capture_output=True, env=self.env, timeout=30)
                self._wait("jobs", self.queue_empty, 15)
            except subprocess.TimeoutExpired:
                pass
        for pid_file in reversed(self.pid_files):  # slurmd, slurmctld, then munged
            try:
                with open(pid_file) as f:
                    pid = int(f.read().split()[0])
            except (OSError, ValueError, IndexError):
                continue
            try:
                os.kill(pid, signal.SIGTERM)
            except ProcessLookupError:
                continue
            if not self._wait(pid_file, lambda: not alive(pid), 10):
                try:
                    os.kill(pid, signal.SIGKILL)
                except ProcessLookupError:
                    pass
        shutil.rmtree(self.dir, ignore_errors=True)
