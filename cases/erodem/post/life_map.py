"""The wall coloured by remaining life: a ParaView field (legacy VTK) and an unrolled PNG map.

VTK: the wall mesh of the run (its STL, whose triangle order is the `tri` column of the wear
files: fix wear/siem writes the global triangle id in STL order) as a legacy VTK POLYDATA file,
binary, one cell per triangle, with the cell fields
    life_s          patch life (s; NaN where the patch has no wear: no finite life)
    log10_life_s    its base-10 logarithm (ParaView colours it linearly = a log scale of life)
    patch_rate_m_s  the patch-averaged penetration rate the life is computed from
    hot_spot        1 on the triangle at the centre of the shortest-lived patch, else 0
Binary, because NaN has no portable ASCII spelling in the legacy format.

PNG: the wall unrolled as in wear_along_pipe.png: inlet leg | bend | outlet leg against the
circumferential angle, coloured by the triangles' patch lives on a log scale (filled between
their centroids), grey where there is no wear, the hot spot marked.
"""

import os

import numpy as np

from erodem_gas.bend import BEND, INLET, OUTLET

from .errors import PostError

# Largest distance (m) allowed between a wear file's centroid and the STL triangle of the same id.
_CENTROID_TOL_M = 1e-6


def stl_triangles(path):
    """Triangles of an ASCII STL as an (n, 3, 3) array of vertices (m)."""
    try:
        with open(path, encoding="ascii", errors="replace") as f:
            rows = [line.split()[1:4] for line in f if line.lstrip().startswith("vertex")]
    except OSError as e:
        raise PostError(f"{path}: cannot read the wall mesh ({e.strerror})") from None
    if not rows or len(rows) % 3:
        raise PostError(f"{path}: not an ASCII STL of triangles ({len(rows)} vertices)")
    return np.array(rows, dtype=float).reshape(-1, 3, 3)


def triangles_of(stl_path, tri, centroid):
    """The STL triangles of the wear file's rows (tri = STL index), checked against the file's
    centroids so that a wall mesh of another run is refused instead of mis-coloured."""
    v = stl_triangles(stl_path)
    tri = np.asarray(tri, dtype=int)
    if tri.min() < 0 or tri.max() >= len(v):
        raise PostError(f"{stl_path}: {len(v)} triangles, but the wear files name triangle "
                        f"{int(tri.max())}: not the run's wall mesh")
    v = v[tri]
    off = np.linalg.norm(v.mean(axis=1) - np.asarray(centroid, dtype=float), axis=1)
    if off.max() > _CENTROID_TOL_M:
        k = int(np.argmax(off))
        raise PostError(f"{stl_path}: triangle {int(tri[k])} lies {off[k]:.3g} m from the wear "
                        "file's centroid: not the run's wall mesh")
    return v


def write_life_vtk(path, vertices, life_s, patch_rate_m_s, hot_spot, title="erodem wall life"):
    """Legacy VTK POLYDATA (binary): 3 points per triangle, the fields of the module docstring."""
    n = len(vertices)
    life = np.where(np.isfinite(life_s), life_s, np.nan).astype(">f8")
    with np.errstate(divide="ignore", invalid="ignore"):
        log_life = np.log10(life.astype(float)).astype(">f8")
    hot = np.zeros(n, dtype=">i4")
    if hot_spot >= 0:
        hot[hot_spot] = 1
    cells = np.column_stack([np.full(n, 3), np.arange(3 * n).reshape(n, 3)]).astype(">i4")
    with open(path, "wb") as f:
        w = lambda s: f.write(s.encode("ascii"))
        w(f"# vtk DataFile Version 3.0\n{title[:255]}\nBINARY\nDATASET POLYDATA\n")
        w(f"POINTS {3 * n} double\n")
        f.write(np.asarray(vertices, dtype=">f8").reshape(-1, 3).tobytes())
        w(f"\nPOLYGONS {n} {4 * n}\n")
        f.write(cells.tobytes())
        w(f"\nCELL_DATA {n}\n")
        for name, arr, kind in (("life_s", life, "double"), ("log10_life_s", log_life, "double"),
                                ("patch_rate_m_s", np.asarray(patch_rate_m_s, dtype=">f8"),
                                 "double"), ("hot_spot", hot, "int")):
            w(f"SCALARS {name} {kind} 1\nLOOKUP_TABLE default\n")
            f.write(arr.tobytes())
            w("\n")


def unrolled(bend, centroid):
    """(part, x, phi) of every triangle: x = distance before the bend start on the inlet leg (m,
    negative), bend angle (deg) in the bend, distance after the bend end on the outlet leg (m)."""
    loc = bend.locate(centroid)
    x = np.where(loc.part == BEND, loc.bend_angle_deg, loc.axial_m)
    return loc.part, x, loc.circumferential_angle_deg


def _fill(ax, x, y, life, norm):
    """Colour the unrolled wall between the triangle centroids: a Delaunay triangulation of the
    centroids (x scaled to the y range first: Delaunay is not scale-free), each of its triangles
    the geometric mean of its corners' lives; a triangle with a corner without wear is left out,
    so the grey axes background shows where there is no wear."""
    from matplotlib.tri import Triangulation
    ax.set_facecolor("0.8")
    if len(x) < 3:
        return None
    span = np.ptp(x) or 1.0
    tri = Triangulation((x - x.min()) / span * 360.0, y).triangles
    corners = life[tri]
    ok = np.all(np.isfinite(corners) & (corners > 0), axis=1)
    if not np.any(ok):
        return None
    face = np.exp(np.mean(np.log(np.where(ok[:, None], corners, 1.0)), axis=1))
    t = Triangulation(x, y, triangles=tri[ok])
    return ax.tripcolor(t, facecolors=face[ok], norm=norm, cmap="viridis", edgecolors="none")


def plot_life_map(bend, centroid, life_s, hot_spot, path, title="", label="patch life (s)"):
    """Unrolled wall, colour = patch life on a log scale (grey dots: no wear)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.colors import LogNorm

    part, x, phi = unrolled(bend, centroid)
    life = np.asarray(life_s, dtype=float)
    ok = np.isfinite(life) & (life > 0)
    if not np.any(ok):
        raise PostError("life map: no patch has a finite life (no wear)")
    norm = LogNorm(vmin=np.min(life[ok]), vmax=max(np.max(life[ok]), 1.0001 * np.min(life[ok])))
    fig, axes = plt.subplots(1, 3, figsize=(11, 4.2), sharey=True,
                             gridspec_kw={"width_ratios": [1, 1.6, 1]})
    sc = None
    for ax, which, xl in ((axes[0], INLET, "inlet leg: before bend start (m)"),
                          (axes[1], BEND, "bend angle theta (deg)"),
                          (axes[2], OUTLET, "outlet leg: after bend end (m)")):
        m = part == which
        sc = _fill(ax, x[m], phi[m], np.where(ok, life, np.nan)[m], norm) or sc
        if hot_spot >= 0 and part[hot_spot] == which:
            ax.plot(x[hot_spot], phi[hot_spot], "x", color="red", ms=10, mew=2,
                    label="hot spot (shortest life)")
            ax.legend(fontsize=8, loc="lower right")
        ax.set_xlabel(xl, fontsize=9)
        ax.grid(alpha=0.3)
    axes[1].set_xlim(0.0, bend.angle_deg)
    axes[0].set_ylim(-180, 180)
    axes[0].set_yticks([-180, -90, 0, 90, 180])
    axes[0].set_yticklabels(["-180\nintrados", "-90", "0\nextrados", "90", "180\nintrados"],
                            fontsize=8)
    axes[0].set_ylabel("circumferential angle phi (deg)")
    sc = sc or matplotlib.cm.ScalarMappable(norm=norm, cmap="viridis")
    cb = fig.colorbar(sc, ax=axes.tolist(), pad=0.01)
    cb.set_label(label + ", log scale")
    fig.suptitle(title or "remaining wall life per patch (grey: no wear)", fontsize=10)
    fig.savefig(path, dpi=120)
    plt.close(fig)


def write_life_map(out_dir, bend, wear, res, stl_path=None, title="", label="patch life (s)"):
    """wall_life_map.png, and wall_life.vtk when the wall mesh is given; returns the paths."""
    paths = {}
    if res.hot_spot < 0:
        return paths
    png = os.path.join(out_dir, "wall_life_map.png")
    if not title and res.refused:
        title = f"remaining wall life per patch (grey: no wear); no life given: {res.refused}"
    plot_life_map(bend, wear.centroid, res.patch_life_s, res.hot_spot, png, title, label)
    paths["png"] = png
    if stl_path:
        verts = triangles_of(stl_path, wear.tri, wear.centroid)
        vtk = os.path.join(out_dir, "wall_life.vtk")
        write_life_vtk(vtk, verts, res.patch_life_s, res.patch_rate_m_s, res.hot_spot)
        paths["vtk"] = vtk
    return paths


def plot_life_panels(panels, bend_angle_deg, path, title="", label="patch life (s)"):
    """Bend walls of several runs, one row each, one log colour scale.
    panels = [(label, theta_deg, phi_deg, life, hot index or -1)] (bend triangles only)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.colors import LogNorm

    finite = [p[3][np.isfinite(p[3]) & (p[3] > 0)] for p in panels]
    finite = np.concatenate(finite) if finite else np.zeros(0)
    if not len(finite):
        raise PostError("life maps: no run has a patch with a finite life")
    norm = LogNorm(vmin=finite.min(), vmax=max(finite.max(), 1.0001 * finite.min()))
    fig, axes = plt.subplots(len(panels), 1, figsize=(9, 1.0 + 2.2 * len(panels)), sharex=True,
                             squeeze=False)
    sc = None
    for ax, (lbl, theta, phi, life, hot) in zip(axes[:, 0], panels):
        sc = _fill(ax, theta, phi, life, norm) or sc
        if hot >= 0:
            ax.plot(theta[hot], phi[hot], "x", color="red", ms=9, mew=2)
        ax.set_xlim(0.0, bend_angle_deg)
        ax.set_ylim(-180, 180)
        ax.set_yticks([-180, 0, 180])
        ax.set_yticklabels(["-180", "0 extr.", "180"], fontsize=8)
        ax.set_ylabel("phi (deg)", fontsize=9)
        ax.set_title(lbl, fontsize=9, loc="left")
    axes[-1, 0].set_xlabel("bend angle theta (deg), 0 = bend inlet")
    sc = sc or matplotlib.cm.ScalarMappable(norm=norm, cmap="viridis")
    cb = fig.colorbar(sc, ax=axes[:, 0].tolist(), pad=0.02)
    cb.set_label(label + ", log scale")
    fig.suptitle(title or "remaining wall life per patch (x: hot spot; grey: no wear)",
                 fontsize=10)
    fig.savefig(path, dpi=120)
    plt.close(fig)
