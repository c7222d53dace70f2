"""One scenario on one fresh server, start to trace: simserver-lite (sync mode, beam
and vision noise off) or the stock rcssserver3d through the refserver scripts
(start_server.sh with REF_GROUND_TRUTH=1, which also turns beam noise off, on
random free ports above 4000, working in a temporary directory)."""
import os
import random
import socket
import tempfile

from rc3d.fidelity.stock import LITE_EXE, LiteServer, StockServer, tools_dir
from rc3d.referee.monitor_log import log_line
from rc3d.referee.scenario import load
from rc3d.referee.session import Session
from rc3d.referee.trace import make_trace

LITE_FLAGS = ("--noise", "off", "--sync-timeout", "60")
STOCK_SERVER_NAME = "rcssserver3d 0.7.3"
LITE_SERVER_NAME = "simserver-lite"


def _free_port_pair():
    """Two consecutive ports above 4000 that nothing listens on now."""
    for _ in range(50):
        base = random.randrange(4100, 60000, 2)
        if all(_is_free(p) for p in (base, base + 1)):
            return base, base + 1
    raise SystemExit("no free port pair found for the stock server")


def _is_free(port):
    with socket.socket() as s:
        try:
            s.bind(("127.0.0.1", port))
        except OSError:
            return False
    return True


def start_server(kind, seed=1, lite_exe=None, stock_ref=None, tools=None, run_dir=None):
    """(server, description): a LiteServer or StockServer (working in run_dir),
    started."""
    if kind == "lite":
        exe = lite_exe or LITE_EXE
        if not os.access(exe, os.X_OK):
            raise SystemExit(f"{exe} is not built (run ./run build)")
        return LiteServer(exe, seed, LITE_FLAGS), LITE_SERVER_NAME
    ref = stock_ref or os.environ.get("REF")
    if not ref:
        raise SystemExit("the stock server needs its refserver build: --stock REF (or $REF)")
    folder = tools_dir(tools, "rc3d.referee")
    return StockServer(ref, folder, seed, *_free_port_pair(), run_dir=run_dir), STOCK_SERVER_NAME


def run_scenario(name, kind="lite", log=lambda s: None, monitor_log=None, **server_options):
    """Loads the scenario, runs it on a fresh server of `kind`, returns its trace;
    monitor_log: a file to write every monitor message to, one per line."""
    scn = load(name)
    # The stock server's run dir (its log, its HOME) goes when the run is over.
    with tempfile.TemporaryDirectory(prefix="rc3d-referee-") as run_dir:
        server, description = start_server(kind, run_dir=run_dir, **server_options)
        try:
            record = Session(scn, "127.0.0.1", *server.ports, log=log).run()
        finally:
            server.stop()
    if monitor_log:
        with open(monitor_log, "w") as f:
            f.writelines(log_line(m) for m in record["messages"])
    return make_trace(record, description)
