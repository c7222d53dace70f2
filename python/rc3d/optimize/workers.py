"""The Dask cluster the optimizer's episodes run on, and how its workers import this
package (the tasks are rc3d.optimize.evaluate's functions, sent by name).

- LocalCluster (the default, --workers N): worker processes started here. They
  inherit this process's environment and sys.path, so they import rc3d as it does
  (./run sets PYTHONPATH=python).
- --scheduler tcp://HOST:PORT: workers started elsewhere (`dask worker ...`). The
  package goes to each of them as a zip (Client.upload_file puts it on their
  sys.path, also for workers that join later), so they need no PYTHONPATH; they do
  need the repository built at the same path, whose executables the episodes run.
"""

import os
import tempfile
import zipfile

from rc3d.paths import PYTHON_ROOT

PACKAGE = "rc3d"


def package_zip(directory):
    """Every .py file of the package in directory/rc3d.zip (importable by zipimport
    with the zip on sys.path); returns its path."""
    path = os.path.join(directory, f"{PACKAGE}.zip")
    root = os.path.join(PYTHON_ROOT, PACKAGE)
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as z:
        for folder, dirs, files in os.walk(root):
            dirs[:] = sorted(d for d in dirs if d != "__pycache__")
            for name in sorted(files):
                if name.endswith(".py"):
                    full = os.path.join(folder, name)
                    z.write(full, os.path.relpath(full, PYTHON_ROOT))
    return path


def connect(args):
    """A Dask client: on args.scheduler (the package uploaded to its workers), else on
    a LocalCluster of args.workers single-threaded worker processes."""
    from distributed import Client, LocalCluster
    if args.scheduler:
        client = Client(args.scheduler, timeout=f"{args.scheduler_timeout}s")
        with tempfile.TemporaryDirectory(prefix="rc3d-upload-") as d:
            client.upload_file(package_zip(d))
        return client
    cluster = LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True,
                           dashboard_address=":0")
    return Client(cluster)
