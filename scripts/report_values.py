"""Values of a run's summary for the report's tables: a dotted path into summary.json and a
number printed to a few digits (make_report.py, domains_report.py)."""


def get(d, path):
    """d["a"]["b"] for path "a.b", or None where a key is missing."""
    for k in path.split("."):
        if not isinstance(d, dict) or k not in d:
            return None
        d = d[k]
    return d


def num(x, scale=1.0, digits=4):
    """x * scale to `digits` significant digits, or "-" when x is not a number."""
    try:
        return f"{float(x) * scale:.{digits}g}"
    except (TypeError, ValueError):
        return "-"
