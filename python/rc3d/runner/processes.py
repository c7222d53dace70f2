"""The executables of a build the runner starts: rc3d-scenario (a scenario file as
JSON) and simserver-lite (on ports the kernel picks)."""

import json
import os
import queue
import re
import subprocess
import threading
import time

from rc3d.runner.errors import RunnerError

SERVER_START_TIMEOUT_S = 15


def tool(build, *parts):
    """The executable build/parts..., or RunnerError when it is not built."""
    path = os.path.join(build, *parts)
    if not os.access(path, os.X_OK):
        raise RunnerError(f"{path} is not built (run ./run build)")
    return path


def load_scenario(build, name):
    """Validated scenario as a dict (rc3d-scenario json); errors are file:line: reason."""
    exe = tool(build, "scenarios", "rc3d-scenario")
    proc = subprocess.run([exe, "json", name], capture_output=True, text=True)
    if proc.returncode != 0:
        raise RunnerError(proc.stderr.strip() or f"rc3d-scenario failed on {name}")
    return json.loads(proc.stdout)


def start_server(build, out_dir, seed=1, vision_ground_truth=False, sync=True,
                 ground_truth_log=True, extra_args=(), preexec_fn=None, sync_timeout_s=10):
    """simserver-lite on ports of its own (port 0: the kernel picks), in sync mode
    unless sync is False (real time; sync mode closes an agent silent for
    sync_timeout_s), logging into out_dir (server.log, and the
    ground truth of every cycle in server_log.csv unless ground_truth_log is False;
    extra_args go last; preexec_fn runs in the child before the exec) -> (process,
    agent port, monitor port, command line)."""
    exe = tool(build, "simserver-lite", "simserver-lite")
    cmd = [exe, "--agent-port", "0", "--monitor-port", "0", "--seed", str(seed)]
    if sync:
        cmd += ["--sync", "--sync-timeout", f"{sync_timeout_s:g}"]
    if ground_truth_log:
        cmd += ["--log", os.path.join(out_dir, "server_log.csv")]
    if vision_ground_truth:
        cmd.append("--ground-truth-in-see")
    cmd += list(extra_args)
    with open(os.path.join(out_dir, "server.log"), "w") as log:  # the server keeps its copy
        proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=log, text=True,
                                preexec_fn=preexec_fn)
    lines = queue.Queue()
    threading.Thread(target=lambda: [lines.put(l) for l in proc.stdout], daemon=True).start()
    deadline = time.time() + SERVER_START_TIMEOUT_S
    while time.time() < deadline:
        try:
            line = lines.get(timeout=0.2)
        except queue.Empty:
            if proc.poll() is not None:
                break
            continue
        m = re.search(r"agent port (\d+) monitor port (\d+)", line)
        if m:
            return proc, int(m.group(1)), int(m.group(2)), " ".join(cmd)
    proc.kill()
    raise RunnerError("simserver-lite did not print its ports (see server.log)")
