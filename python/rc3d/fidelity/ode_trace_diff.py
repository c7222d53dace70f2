"""Compare two ode_trace files (libode_trace.so) number for number.

    ./run fidelity ode_trace_diff A.trace B.trace [--step N] [--max 20] [--ulps]

Prints, for every record kind (world, mass, joint, contact, pre/post body), the
first step in which A and B differ and the first differing fields there, with
both values and their difference (in float ulps with --ulps). --step N prints
every differing record of step N instead. Records are matched by phase, step,
kind and index (creation order), so both servers must create their bodies and
joints in the same order; a count difference is reported as such. By default only
what ODE computes with is compared (world, mass, joint, contact, body); the op
and space records (--kinds all) differ harmlessly at creation, where SimSpark
sets each rotation and keeps the goals in spaces of their own.
"""
import argparse
import math
import struct
import sys


def parse(path):
    """{(step, phase, kind, index): [(field, [values])]} and the step order."""
    records = {}
    with open(path) as f:
        for line in f:
            tok = line.split()
            if len(tok) < 3:
                continue
            phase, step, kind = tok[0], int(tok[1]), tok[2]
            rest = tok[3:]
            index = 0
            if kind != "world":
                index = int(rest[0])
                rest = rest[1:]
            fields = []
            name, values = None, []
            for t in rest:
                try:
                    v = float.fromhex(t) if ("0x" in t or t in ("inf", "-inf", "nan")) else int(t)
                except ValueError:
                    if name is not None:
                        fields.append((name, values))
                    name, values = t, []
                    continue
                values.append(v)
            if name is not None:
                fields.append((name, values))
            records[(step, phase, kind, index)] = fields
    return records


def float_ulps(a, b):
    """Distance of a and b in float32 ulps (both rounded to float)."""
    def key(x):
        i = struct.unpack("<i", struct.pack("<f", x))[0]
        return i if i >= 0 else -(i & 0x7FFFFFFF)
    try:
        return abs(key(a) - key(b))
    except (OverflowError, struct.error):
        return math.inf


def field_diffs(fa, fb, ulps):
    out = []
    for (na, va), (nb, vb) in zip(fa, fb):
        if na != nb or len(va) != len(vb):
            out.append(f"{na}/{nb}: layout differs")
            continue
        for i, (x, y) in enumerate(zip(va, vb)):
            if x == y or (isinstance(x, float) and math.isnan(x) and math.isnan(y)):
                continue
            d = f"{float_ulps(x, y)} ulp" if ulps else f"{y - x:+.3g}"
            out.append(f"{na}[{i}] {x!r} vs {y!r} ({d})")
    if len(fa) != len(fb):
        out.append(f"{len(fa)} vs {len(fb)} fields")
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("a")
    ap.add_argument("b")
    ap.add_argument("--step", type=int, help="print every differing record of this step")
    ap.add_argument("--max", type=int, default=12, help="fields shown per record")
    ap.add_argument("--ulps", action="store_true", help="differences in float32 ulps")
    ap.add_argument("--kinds", default="world,mass,joint,contact,body",
                    help="comma-separated record kinds to compare (default: the physics ones; "
                         "add op (body setters in call order) and space (each space's geom "
                         "list) to see why contacts come in another order), or all")
    args = ap.parse_args()
    try:
        a, b = parse(args.a), parse(args.b)
    except (OSError, ValueError) as e:
        print(f"ode_trace_diff: {e}", file=sys.stderr)
        return 2
    kinds = None if args.kinds == "all" else set(args.kinds.split(","))
    steps = sorted({k[0] for k in a} & {k[0] for k in b})
    if not steps:
        print("no common steps")
        return 1
    first = {}
    for key in sorted(set(a) | set(b)):
        step, phase, kind, index = key
        label = f"{phase} {kind}"
        if kinds and kind not in kinds:
            continue
        if args.step is not None and step != args.step:
            continue
        if step > steps[-1]:
            continue
        if key not in a or key not in b:
            diffs = [f"only in {'b' if key not in a else 'a'}"]
        else:
            diffs = field_diffs(a[key], b[key], args.ulps)
        if not diffs:
            continue
        if args.step is not None:
            print(f"step {step} {label} {index}: " + "; ".join(diffs[: args.max]))
        elif label not in first:
            first[label] = (step, index, diffs)
    if args.step is None:
        print(f"{len(steps)} common steps ({steps[0]}-{steps[-1]})")
        for label, (step, index, diffs) in sorted(first.items(), key=lambda kv: kv[1][0]):
            print(f"{label}: first differs in step {step}, index {index}: " + "; ".join(diffs[: args.max]))
        if not first:
            print("identical")
    return 0


if __name__ == "__main__":
    sys.exit(main())
