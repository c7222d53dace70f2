"""The two servers of the side-by-side tools, started the same way for closed_loop and
speed: the stock rcssserver3d by the refserver scripts, simserver-lite directly."""

import os
import signal
import subprocess
from pathlib import Path

from rc3d.paths import repo_path

TOOLS_ENV = "RC3D_STOCK_TOOLS_DIR"
TOOLS_SCRIPTS = ("start_server.sh", "stop_server.sh")
LITE_EXE = repo_path("build", "release", "simserver-lite", "simserver-lite")


def tools_dir(given, tool, needs=TOOLS_SCRIPTS):
    """The refserver scripts folder: `given` (--tools), else $RC3D_STOCK_TOOLS_DIR;
    SystemExit naming both when neither is set or a script in `needs` is missing."""
    folder = given or os.environ.get(TOOLS_ENV)
    if not folder:
        raise SystemExit(f"{tool}: where are the stock server's refserver scripts "
                         f"({', '.join(needs)})? Give --tools DIR or set {TOOLS_ENV}")
    for name in needs:
        if not (Path(folder) / name).exists():
            raise SystemExit(f"{tool}: no {name} in {folder} (--tools or {TOOLS_ENV})")
    return Path(folder)


class StockServer:
    """start_server.sh / stop_server.sh of the refserver tools (REF: its build)."""

    def __init__(self, ref, tools, seed, agent_port, monitor_port, run_dir=None):
        """run_dir: the server's working dir (REF_RUN_DIR; default the scripts' own,
        REF/runs/AP-MP)."""
        self.tools, self.env = tools, dict(os.environ, REF=ref)
        if run_dir:
            self.env["REF_RUN_DIR"] = str(run_dir)
        env = dict(self.env, REF_GROUND_TRUTH="1", REF_SEED=str(seed))
        out = subprocess.run([str(tools / "start_server.sh"), str(agent_port), str(monitor_port)],
                             env=env, capture_output=True, text=True, timeout=120)
        if out.returncode != 0 or not out.stdout.strip().isdigit():
            raise SystemExit(f"the stock server did not start: {out.stderr.strip()}")
        self.pid = out.stdout.strip()
        self.ports = (agent_port, monitor_port)

    def stop(self):
        subprocess.run([str(self.tools / "stop_server.sh"), self.pid], env=self.env,
                       capture_output=True, timeout=60)


class LiteServer:
    """The simserver-lite executable on ports it picks itself, sync mode, with `flags`
    (default: ground truth in See)."""

    def __init__(self, exe, seed, flags=("--ground-truth-in-see",)):
        self.proc = subprocess.Popen([exe, "--agent-port", "0", "--monitor-port", "0", "--sync",
                                      *flags, "--seed", str(seed)],
                                     stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
        line = self.proc.stdout.readline().split()
        if len(line) < 7 or line[0] != "simserver-lite:":
            self.stop()
            raise SystemExit(f"{exe} did not start (printed {' '.join(line)!r})")
        self.ports = (int(line[3]), int(line[6]))

    def stop(self):
        self.proc.send_signal(signal.SIGINT)
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()
