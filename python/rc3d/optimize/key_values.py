"""The `key: value` parameter files the agent reads (`--kick-params`, `--get-up-params`):
numbers by key, `#` comments, written and read by the kick and get-up optimisers."""


def key_values_text(values, header=""):
    """`header`, then one `key: value` line per entry (5 significant digits)."""
    return header + "".join(f"{k}: {v:.5g}\n" for k, v in values.items())


def read_key_values(text, skip=()):
    """The numbers of a parameter text by key, comments dropped, the keys in `skip`
    (not numbers, such as the kick's `shape`) left out; a later line of a key wins."""
    values = {}
    for line in text.splitlines():
        line = line.split("#")[0].strip()
        if ":" in line:
            k, v = (s.strip() for s in line.split(":", 1))
            if k not in skip:
                values[k] = float(v)
    return values
