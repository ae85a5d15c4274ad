"""Reads an ASCII OpenFOAM polyMesh (points, faces, boundary) and writes its patches as STL.

The STL files are triangulated from the very boundary faces OpenFOAM uses, so the LIGGGHTS wall
and the gas-mesh wall coincide exactly (no second discretisation of the pipe surface). Each
quad face is split along its diagonal 0-2; triangle normals keep OpenFOAM's orientation (out of
the gas domain).
"""
import os
import re

import numpy as np

from .errors import CaseError


def _strip_header(text):
    """Body of an OpenFOAM file after the FoamFile header and comments."""
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    text = re.sub(r"//[^\n]*", "", text)
    return re.sub(r"FoamFile\s*\{.*?\}", "", text, count=1, flags=re.S)


def _read(path):
    try:
        with open(path, encoding="utf-8") as f:
            text = f.read()
    except (OSError, UnicodeDecodeError) as e:
        raise CaseError(f"cannot read {path}: {e}")
    if re.search(r"format\s+binary", text[:2000]):
        raise CaseError(f"{path} is binary; set writeFormat ascii in system/controlDict")
    return _strip_header(text)


def read_points(path):
    body = _read(path)
    m = re.search(r"(\d+)\s*\(", body)
    if not m:
        raise CaseError(f"{path}: no point list")
    n = int(m.group(1))
    nums = re.findall(r"\(([^()]*)\)", body[m.end():])
    pts = np.array([[float(c) for c in s.split()] for s in nums[:n]])
    if pts.shape != (n, 3):
        raise CaseError(f"{path}: expected {n} points, read {pts.shape}")
    return pts


def read_faces(path):
    body = _read(path)
    m = re.search(r"(\d+)\s*\(", body)
    if not m:
        raise CaseError(f"{path}: no face list")
    n = int(m.group(1))
    faces = [[int(c) for c in s.split()] for s in re.findall(r"\d+\(([^()]*)\)", body[m.end():])]
    if len(faces) != n:
        raise CaseError(f"{path}: expected {n} faces, read {len(faces)}")
    return faces


def read_boundary(path):
    """{patch name: (type, start face, n faces)}."""
    body = _read(path)
    patches = {}
    for name, entries in re.findall(r"(\w+)\s*\{([^{}]*)\}", body):
        get = lambda key: re.search(key + r"\s+([^;\s]+)\s*;", entries).group(1)
        patches[name] = (get("type"), int(get("startFace")), int(get("nFaces")))
    if not patches:
        raise CaseError(f"{path}: no patches")
    return patches


class PolyMesh:
    def __init__(self, foam_dir):
        d = os.path.join(foam_dir, "constant", "polyMesh")
        self.points = read_points(os.path.join(d, "points"))
        self.faces = read_faces(os.path.join(d, "faces"))
        self.boundary = read_boundary(os.path.join(d, "boundary"))

    def patch_faces(self, name):
        if name not in self.boundary:
            raise CaseError(f"patch '{name}' not in the mesh; patches: {', '.join(self.boundary)}")
        _, start, n = self.boundary[name]
        return self.faces[start:start + n]

    def patch_triangles(self, name):
        """(n, 3) point indices: every face fanned from its first vertex."""
        tris = [(f[0], f[i], f[i + 1]) for f in self.patch_faces(name) for i in range(1, len(f) - 1)]
        return np.array(tris, dtype=int)


def write_stl(path, solid, points, tris):
    """ASCII STL in the mesh's units (metres)."""
    p = points[tris]
    n = np.cross(p[:, 1] - p[:, 0], p[:, 2] - p[:, 0])
    n /= np.linalg.norm(n, axis=1)[:, None]
    out = [f"solid {solid}"]
    for k in range(len(tris)):
        out.append("  facet normal {:.9e} {:.9e} {:.9e}".format(*n[k]))
        out.append("    outer loop")
        for j in range(3):
            out.append("      vertex {:.12e} {:.12e} {:.12e}".format(*p[k, j]))
        out.append("    endloop")
        out.append("  endfacet")
    out.append(f"endsolid {solid}")
    with open(path, "w", encoding="ascii") as f:
        f.write("\n".join(out) + "\n")


def read_stl_vertices(path):
    """Vertices of an ASCII STL, (3 n_triangles, 3)."""
    with open(path, encoding="ascii") as f:
        rows = [l.split()[1:4] for l in f if l.lstrip().startswith("vertex")]
    return np.array(rows, dtype=float)
