"""VTK snapshots of a run (fields/*.vtu, *.vtr and their .pvd time series), read through VTK's XML
readers into numpy arrays on first use."""
import os
import xml.etree.ElementTree as ElementTree

import numpy as np


def _vtk():
    # Imported on first use: reading a summary or a history needs no VTK.
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOXML import vtkXMLRectilinearGridReader, vtkXMLUnstructuredGridReader
    return vtk_to_numpy, vtkXMLUnstructuredGridReader, vtkXMLRectilinearGridReader


def _arrays(data, vtk_to_numpy):
    return {data.GetArrayName(i): vtk_to_numpy(data.GetArray(i)) for i in range(data.GetNumberOfArrays())}


class Snapshot:
    """One snapshot file. Its arrays are read when first asked for:
    point_data, cell_data: {name: array (n,) or (n, components)};
    an unstructured grid (.vtu): points (n, 3), cell_types (n,), cells (list of point-index arrays,
    or one (n, k) array when every cell has k points);
    a rectilinear grid (.vtr): x, y, z (the point coordinates per axis), shape (cells per axis),
    and on_grid(name) for a cell array as (nx, ny, nz[, components])."""

    def __init__(self, path, time=None):
        self.path = path
        self.time = time
        self._data = None

    def __repr__(self):
        return f"Snapshot({os.path.basename(self.path)!r}, time={self.time})"

    @property
    def kind(self):
        """'unstructured' (.vtu) or 'rectilinear' (.vtr)."""
        return "rectilinear" if self.path.endswith(".vtr") else "unstructured"

    def _load(self):
        if self._data is not None:
            return self._data
        if not os.path.exists(self.path):
            raise FileNotFoundError(f"shockfrac: no snapshot file {self.path}")
        vtk_to_numpy, unstructured, rectilinear = _vtk()
        reader = rectilinear() if self.kind == "rectilinear" else unstructured()
        reader.SetFileName(self.path)
        reader.Update()
        grid = reader.GetOutput()
        if grid is None or grid.GetNumberOfPoints() == 0:
            raise ValueError(f"shockfrac: VTK could not read {self.path} (empty or not a VTK XML file)")
        d = {"point_data": _arrays(grid.GetPointData(), vtk_to_numpy),
             "cell_data": _arrays(grid.GetCellData(), vtk_to_numpy)}
        if self.kind == "rectilinear":
            d["x"], d["y"], d["z"] = (vtk_to_numpy(c) for c in (grid.GetXCoordinates(),
                                                                 grid.GetYCoordinates(),
                                                                 grid.GetZCoordinates()))
            d["shape"] = tuple(max(n - 1, 1) for n in grid.GetDimensions())
        else:
            d["points"] = vtk_to_numpy(grid.GetPoints().GetData())
            d["cell_types"] = vtk_to_numpy(grid.GetCellTypesArray())
            connectivity = vtk_to_numpy(grid.GetCells().GetConnectivityArray())
            offsets = vtk_to_numpy(grid.GetCells().GetOffsetsArray())
            sizes = np.diff(offsets)
            if sizes.size and np.all(sizes == sizes[0]):
                d["cells"] = connectivity.reshape(-1, int(sizes[0]))
            else:
                d["cells"] = [connectivity[a:b] for a, b in zip(offsets[:-1], offsets[1:])]
        self._data = d
        return d

    @property
    def point_data(self):
        return self._load()["point_data"]

    @property
    def cell_data(self):
        return self._load()["cell_data"]

    def __getitem__(self, name):
        """A cell or point array by name (cell data first)."""
        d = self._load()
        for where in ("cell_data", "point_data"):
            if name in d[where]:
                return d[where][name]
        known = sorted(d["cell_data"]) + sorted(d["point_data"])
        raise KeyError(f"shockfrac: {self.path} has no array {name!r} (it has {', '.join(known)})")

    def _grid_item(self, key, kind):
        if self.kind != kind:
            raise AttributeError(f"shockfrac: {key} belongs to a {kind} snapshot, "
                                 f"{os.path.basename(self.path)} is {self.kind}")
        return self._load()[key]

    points = property(lambda self: self._grid_item("points", "unstructured"))
    cells = property(lambda self: self._grid_item("cells", "unstructured"))
    cell_types = property(lambda self: self._grid_item("cell_types", "unstructured"))
    x = property(lambda self: self._grid_item("x", "rectilinear"))
    y = property(lambda self: self._grid_item("y", "rectilinear"))
    z = property(lambda self: self._grid_item("z", "rectilinear"))
    shape = property(lambda self: self._grid_item("shape", "rectilinear"))

    def on_grid(self, name):
        """A rectilinear cell array indexed [i, j, k] (x fastest in the file)."""
        values = self[name]
        shape = self.shape
        return values.reshape(tuple(reversed(shape)) + values.shape[1:]).transpose(
            (2, 1, 0) + tuple(range(3, values.ndim + 2)))


class FieldSeries:
    """The snapshots of one field (solid or fluid) in time order, from its .pvd collection (or,
    without one, the NNNN files). series.times is a numpy array; series[i] a Snapshot;
    series.at(t) the snapshot nearest to t."""

    def __init__(self, snapshots):
        self.snapshots = list(snapshots)

    @classmethod
    def from_folder(cls, folder, name):
        """The series `name` ('solid' or 'fluid') of a fields folder; None when it has none."""
        pvd = os.path.join(folder, name + ".pvd")
        if os.path.exists(pvd):
            root = ElementTree.parse(pvd).getroot()
            return cls(Snapshot(os.path.join(folder, d.get("file")), float(d.get("timestep")))
                       for d in root.iter("DataSet"))
        if not os.path.isdir(folder):
            return None
        files = sorted(f for f in os.listdir(folder)
                       if f.startswith(name + "_") and f.endswith((".vtu", ".vtr")))
        return cls(Snapshot(os.path.join(folder, f)) for f in files) if files else None

    def __len__(self):
        return len(self.snapshots)

    def __getitem__(self, index):
        return self.snapshots[index]

    def __iter__(self):
        return iter(self.snapshots)

    def __repr__(self):
        return f"FieldSeries({len(self)} snapshots)"

    @property
    def times(self):
        return np.array([np.nan if s.time is None else s.time for s in self.snapshots])

    def at(self, time):
        """The snapshot whose time is nearest to `time` (s)."""
        if not self.snapshots:
            raise IndexError("shockfrac: the series has no snapshot")
        return self.snapshots[int(np.nanargmin(np.abs(self.times - time)))]
