"""The runner's CSV files (agent.csv, ground_truth.csv, scene_graph.csv,
server_log.csv): read by their header names into dicts, written from dicts."""

import os


def csv_row(header, parts):
    """One CSV row as a dict: numbers as floats, anything else as the text."""
    row = {}
    for k, v in zip(header, parts):
        try:
            row[k] = float(v)
        except ValueError:
            row[k] = v
    return row


def read_header(path):
    """The column names of a CSV file, [] when it is missing or empty."""
    try:
        with open(path) as f:
            line = f.readline().strip()
    except OSError:
        return []
    return line.split(",") if line else []


def read_csv(path):
    """Every complete row of the file as a dict by the header's names ([] if missing)."""
    if not os.path.exists(path):
        return []
    with open(path) as f:
        header = f.readline().strip().split(",")
        rows = []
        for line in f:
            parts = line.strip().split(",")
            if len(parts) == len(header):
                rows.append(csv_row(header, parts))
    return rows


def read_csv_tail(path):
    """The last complete row of a file that is still being written, or None."""
    try:
        with open(path, "rb") as f:
            header = f.readline().decode().strip().split(",")
            f.seek(0, 2)
            size = f.tell()
            f.seek(max(0, size - 2048))
            lines = f.read().decode(errors="replace").strip().split("\n")
            parts = lines[-1].split(",")
            if len(parts) != len(header):
                return None
            return csv_row(header, parts)
    except OSError:
        return None


def write_csv(path, rows):
    """Rows of dicts (the first row's keys are the columns) -> a CSV file; floats with
    six decimals. Nothing is written for no rows."""
    if not rows:
        return
    keys = list(rows[0].keys())
    with open(path, "w") as f:
        f.write(",".join(keys) + "\n")
        for r in rows:
            f.write(",".join(f"{r[k]:.6f}" if isinstance(r[k], float) else str(r[k])
                             for k in keys) + "\n")
