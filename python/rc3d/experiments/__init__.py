"""The experiments of ./run experiment NAME (one module each), and what they share."""


def experiment_parser(name, doc):
    """An argument parser with the options every experiment takes: --build, and
    --results (default results/NAME)."""
    import argparse

    from rc3d.paths import repo_path

    ap = argparse.ArgumentParser(prog=f"./run experiment {name}", description=doc,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default="build/release", help="build folder (default build/release)")
    ap.add_argument("--results", default=repo_path("results", name))
    return ap


def write_report(results, json_name, report, lines):
    """Writes `report` as results/JSON_NAME and `lines` as results/table.md, and
    prints the table."""
    import json
    import os

    with open(os.path.join(results, json_name), "w") as f:
        json.dump(report, f, indent=1)
    text = "\n".join(lines) + "\n"
    with open(os.path.join(results, "table.md"), "w") as f:
        f.write(text)
    print(text)


def run_reporting(name, run, args, errors):
    """run(args); an error of the types `errors` is printed as NAME: message.
    Returns the exit status (0, or 1 after such an error)."""
    import sys

    try:
        run(args)
    except errors as e:
        print(f"{name}: {e}", file=sys.stderr)
        return 1
    return 0

