"""Reads the VTK XML files shockfrac writes (appended raw binary, UInt64 headers) into numpy."""
import re

import numpy as np

_TYPES = {"Float32": np.float32, "Float64": np.float64, "Int64": np.int64, "UInt8": np.uint8}


def read(path):
    """Returns {array name: numpy array (n, components)} for every DataArray of the file."""
    data = open(path, "rb").read()
    start = data.index(b'<AppendedData encoding="raw">') + len(b'<AppendedData encoding="raw">')
    start = data.index(b"_", start) + 1
    header = data[:start].decode("latin-1")
    arrays = {}
    for m in re.finditer(r'<DataArray type="(\w+)" Name="([^"]+)" NumberOfComponents="(\d+)" '
                         r'format="appended" offset="(\d+)"/>', header):
        vtype, name, comps, offset = m.group(1), m.group(2), int(m.group(3)), int(m.group(4))
        at = start + offset
        nbytes = int(np.frombuffer(data[at:at + 8], dtype=np.uint64)[0])
        values = np.frombuffer(data[at + 8:at + 8 + nbytes], dtype=_TYPES[vtype])
        arrays[name] = values.reshape(-1, comps) if comps > 1 else values
    return arrays
