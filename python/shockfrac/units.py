"""Numbers with units as the resolved case and study.csv write them ("0.03 mm", "10 us") in SI."""

_FACTORS = {
    "m": 1.0, "mm": 1e-3, "um": 1e-6, "cm": 1e-2,
    "s": 1.0, "ms": 1e-3, "us": 1e-6, "ns": 1e-9,
    "Pa": 1.0, "kPa": 1e3, "MPa": 1e6, "GPa": 1e9, "bar": 1e5,
    "J": 1.0, "mJ": 1e-3, "J/m2": 1.0, "kg/m3": 1.0, "m/s": 1.0,
}


def to_si(text):
    """'0.03 mm' -> 3e-05, '10 us' -> 1e-05, '2.5' -> 2.5; a number is returned as a float.
    Raises ValueError naming the text for an unknown unit or a value that is not a number."""
    if isinstance(text, (int, float)):
        return float(text)
    parts = str(text).split()
    if len(parts) == 1:
        return float(parts[0])
    if len(parts) == 2 and parts[1] in _FACTORS:
        return float(parts[0]) * _FACTORS[parts[1]]
    raise ValueError(f"to_si: cannot read {text!r} as a number with a unit "
                     f"(known units: {', '.join(_FACTORS)})")
