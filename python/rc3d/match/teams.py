"""The two teams of a match: a command template each, started in a process group of
its own so that stopping it stops every player it started.

A template is a shell command line with placeholders: {host}, {port} (the agent
port), {mport} (the monitor port), {team} (the team name the harness gives that
side) and {players}. `rc3d` stands for our own launcher (`./run team`). Examples:

    'UT_TEAM={team} $RC3D_STOCK_TOOLS_DIR/run_ut_team.sh {port} {mport}'
    'python3 -m rc3d.match.standin --port {port} --team {team} --players {players}'
"""

import ctypes
import os
import signal
import subprocess
import time

from rc3d.paths import python_env, repo_path
from rc3d.runner.errors import RunnerError

OURS = "rc3d"
# Our launcher's agreed command line (./run team: N players, foreground, stops its
# players on SIGTERM).
OURS_TEMPLATE = "{run} team --host {host} --port {port} --team {team} --players {players} " \
                "--log-dir {log_dir}"
STOP_GRACE_S = 5.0
_PR_SET_PDEATHSIG = 1  # prctl(2)


def die_with_parent():
    """In a child before its exec: SIGTERM it when the process that started it dies
    (a harness killed without its clean-up, a Dask worker shut down mid-match), so a
    team or server in a session of its own is not left behind."""
    ctypes.CDLL(None, use_errno=True).prctl(_PR_SET_PDEATHSIG, signal.SIGTERM)


def stop_on_signals():
    """SIGTERM and SIGINT raise KeyboardInterrupt in the main thread, so the harness
    stops what it started and writes its results (also when started in the background,
    where SIGINT comes in ignored)."""
    def interrupt(signum, _frame):
        raise KeyboardInterrupt(f"signal {signum}")
    signal.signal(signal.SIGTERM, interrupt)
    signal.signal(signal.SIGINT, interrupt)


def ours_available():
    """Does ./run have the team launcher yet (`./run --help` lists `team`)?"""
    out = subprocess.run([repo_path("run"), "--help"], capture_output=True, text=True)
    return any(line.split()[:1] == ["team"] for line in out.stdout.splitlines())


def expand(template, host, port, mport, team, players, log_dir):
    """The shell command of a template (or of `rc3d`); RunnerError on an unknown
    placeholder or when `rc3d` is asked for and ./run team does not exist."""
    if template == OURS:
        if not ours_available():
            raise RunnerError("our team launcher `./run team` is not in this build yet; "
                              "give a command template (--left/--right CMD)")
        template = OURS_TEMPLATE
    try:
        return template.format(run=repo_path("run"), host=host, port=port, mport=mport,
                               team=team, players=players, log_dir=log_dir)
    except (KeyError, IndexError) as e:
        raise RunnerError(f"team command {template!r}: unknown placeholder {e} "
                          "(known: {host} {port} {mport} {team} {players})")


class Team:
    """One side's command, running in its own session (process group)."""

    def __init__(self, side, command, log_path):
        self.side = side
        self.command = command
        self.log_path = log_path
        with open(log_path, "w") as log:
            self.proc = subprocess.Popen(["bash", "-c", command], stdout=log,
                                         stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL,
                                         start_new_session=True, env=python_env(),
                                         cwd=repo_path(), preexec_fn=die_with_parent)
        self.exit_seen = False

    def exited(self):
        """The exit code once the command has ended, else None."""
        return self.proc.poll()

    def stop(self):
        """SIGTERM to the whole group, SIGKILL to what is left after STOP_GRACE_S."""
        for sig, wait_s in ((signal.SIGTERM, STOP_GRACE_S), (signal.SIGKILL, 2.0)):
            try:
                os.killpg(self.proc.pid, sig)
            except ProcessLookupError:
                break
            deadline = time.time() + wait_s
            while time.time() < deadline and _group_alive(self.proc.pid):
                self.proc.poll()
                time.sleep(0.05)
            if not _group_alive(self.proc.pid):
                break
        self.proc.poll()


def _group_alive(pgid):
    try:
        os.killpg(pgid, 0)
        return True
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
