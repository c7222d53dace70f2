"""`--server stock`: a fresh stock rcssserver3d 0.7.3 for one match, started by the
refserver scripts (start_server.sh / stop_server.sh in $RC3D_STOCK_TOOLS_DIR, the
build in $REF) on free ports, with competition perceptors, its seed, real time
when asked and its game log recorded; its run dir (server.log, sparkmonitor.log) is
the match folder's stock-run/."""

import os
import shutil
import socket
import subprocess

from rc3d.fidelity.stock import tools_dir
from rc3d.runner.errors import RunnerError

START_TIMEOUT_S = 120


def free_ports(n):
    """n TCP ports the kernel has free now (bound to port 0, then released)."""
    socks = [socket.socket() for _ in range(n)]
    try:
        for s in socks:
            s.bind(("127.0.0.1", 0))
        return [s.getsockname()[1] for s in socks]
    finally:
        for s in socks:
            s.close()


class StockServer:
    """One stock server process; `alive()`, `stop()`, `game_log()`."""

    def __init__(self, out_dir, seed, real_time):
        try:
            self.tools = tools_dir(None, "./run match --server stock")
        except SystemExit as e:
            raise RunnerError(str(e))
        if not os.environ.get("REF"):
            raise RunnerError("--server stock: set REF to the refserver build")
        self.run_dir = os.path.join(out_dir, "stock-run")
        self.env = dict(os.environ, REF_RUN_DIR=self.run_dir, REF_SEED=str(seed),
                        REF_RECORD_LOG="1", REF_REALTIME="1" if real_time else "0")
        self.port, self.mport = free_ports(2)
        out = subprocess.run([str(self.tools / "start_server.sh"), str(self.port),
                              str(self.mport)], env=self.env, capture_output=True, text=True,
                             timeout=START_TIMEOUT_S)
        if out.returncode != 0 or not out.stdout.strip().isdigit():
            raise RunnerError(f"the stock server did not start: {out.stderr.strip()[-300:]}")
        self.pid = int(out.stdout.strip())
        self.command = (f"stock rcssserver3d (pid {self.pid}, ports {self.port}/{self.mport}, "
                        f"{'real time' if real_time else 'sync'}, REF_SEED={seed})")

    def alive(self):
        try:
            os.kill(self.pid, 0)  # started in the background by the script: not our child
        except ProcessLookupError:
            return False
        return True

    def stop(self):
        subprocess.run([str(self.tools / "stop_server.sh"), str(self.pid)], env=self.env,
                       capture_output=True, timeout=60)

    def game_log(self, dest):
        """The recorded sparkmonitor.log copied to dest; dest, or None without one."""
        src = os.path.join(self.run_dir, "sparkmonitor.log")
        if not os.path.exists(src):
            return None
        shutil.copyfile(src, dest)
        return dest
