"""Per-triangle wear from a LIGGGHTS `dump mesh/gran/VTK` file (legacy VTK POLYDATA, CELL_DATA).

For comparing other wear fields on the same bins, e.g. LIGGGHTS' built-in `wear finnie` (field
`wear`: per triangle sum of E dt / area, a depth in m when k_finnie is in 1/Pa, as LIGGGHTS'
MeshModuleStress accumulates it) against SIEM. The dump holds no time, so the
accumulation window is given by the caller. The field is read as
    kind "depth":  W = value * area   (m, e.g. finnie `wear`)
    kind "volume": W = value          (m3, e.g. `siem_volume`)
and the result is a Wear like the CSV reader's, binned the same way.
"""

import math

import numpy as np

from .errors import PostError
from .wearfile import Wear

KINDS = ("depth", "volume")


def read_vtk_dump(path, field, kind="depth", window=None, wall_density=math.nan):
    """Read one dump; window = (start_s, end_s) over which the field accumulated."""
    path = str(path)
    if kind not in KINDS:
        raise PostError(f"{path}: field kind '{kind}' unknown; valid: {', '.join(KINDS)}")
    if window is None or not window[1] > window[0]:
        raise PostError(f"{path}: a VTK dump needs the accumulation window (--window START END, "
                        f"END > START), got {window}")
    try:
        import vtk
        from vtk.util.numpy_support import vtk_to_numpy
    except ImportError:
        raise PostError("reading VTK dumps needs Debian's python3-vtk9") from None
    reader = vtk.vtkPolyDataReader()
    reader.SetFileName(path)
    reader.ReadAllFieldsOn()
    reader.ReadAllScalarsOn()
    reader.Update()
    poly = reader.GetOutput()
    if poly is None or poly.GetNumberOfCells() == 0:
        raise PostError(f"{path}: no triangles read (not a legacy VTK POLYDATA mesh dump?)")
    cd = poly.GetCellData()
    names = [cd.GetArrayName(i) for i in range(cd.GetNumberOfArrays())]
    if field not in names:
        raise PostError(f"{path}: no cell field '{field}'; fields: {', '.join(names) or 'none'}")
    value = vtk_to_numpy(cd.GetArray(field)).astype(float)
    if value.ndim != 1:
        raise PostError(f"{path}: field '{field}' has {value.shape[1]} components; "
                        "a scalar per triangle is needed")
    pts = vtk_to_numpy(poly.GetPoints().GetData()).astype(float)
    n = poly.GetNumberOfCells()
    tri = np.empty((n, 3), dtype=np.int64)
    ids = vtk.vtkIdList()
    for i in range(n):
        poly.GetCellPoints(i, ids)
        if ids.GetNumberOfIds() != 3:
            raise PostError(f"{path}: cell {i} has {ids.GetNumberOfIds()} points; "
                            "only triangle meshes are supported")
        tri[i] = [ids.GetId(k) for k in range(3)]
    v = pts[tri]
    centroid = v.mean(axis=1)
    area = 0.5 * np.linalg.norm(np.cross(v[:, 1] - v[:, 0], v[:, 2] - v[:, 0]), axis=1)
    if np.any(area <= 0):
        raise PostError(f"{path}: triangle {int(np.argmax(area <= 0))} has zero area")
    if np.any(value < 0) or not np.all(np.isfinite(value)):
        raise PostError(f"{path}: field '{field}' has negative or non-finite values")
    W = value * area if kind == "depth" else value
    t0, t1 = float(window[0]), float(window[1])
    nan = np.full(n, np.nan)
    return Wear(source=path, mesh=np.full(n, "vtk", dtype=object), tri=np.arange(n),
                centroid=centroid, area=area, W=W, impacts=nan, E_shear=nan, window_start=t0,
                window_end=t1, duration=t1 - t0, wall_density=float(wall_density),
                meta={"field": field, "kind": kind})
