"""Where the repository and this package are, and how to start a module of it in a
child process (which needs the package on its PYTHONPATH as this process has it)."""

import os
import sys

PYTHON_ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))  # .../python
REPO_ROOT = os.path.dirname(PYTHON_ROOT)


def repo_path(*parts):
    """A path inside the repository, e.g. repo_path("walk", "config")."""
    return os.path.join(REPO_ROOT, *parts)


def python_env(env=None):
    """`env` (default os.environ) with this package's folder first on PYTHONPATH."""
    env = dict(os.environ if env is None else env)
    rest = [p for p in env.get("PYTHONPATH", "").split(os.pathsep) if p and p != PYTHON_ROOT]
    env["PYTHONPATH"] = os.pathsep.join([PYTHON_ROOT] + rest)
    return env


def module_command(module, *args):
    """The command line that runs `python3 -m module args...` with this interpreter;
    start it with env=python_env()."""
    return [sys.executable, "-m", module, *map(str, args)]
