"""Reader for the per-triangle wear CSV written by `fix wear/siem`, and joining of several files.

File format (docs/post.md): from version 2 on the first line is `# schema: erodem.wear_siem.triangles 2`
(a file without it is version 1, the same layout otherwise); `#` comment lines, among them
`# key = value` lines with at least
window_start_s and window_end_s (the accumulation window, s); flow_pressure_Pa, k,
wall_density_kg_m3, time and the mesh id are read when present. Then the header row
    tri,cx_m,cy_m,cz_m,nx,ny,nz,area_m2,E_shear_J,W_m3,impacts,rate_m_s,mass_rate_kg_m2_s
and one row per triangle; W_m3 is the removed volume W = E_shear / (k p) (docs/model.md eq. 27-28).

Several files of one run are joined by `assemble`: files of one window but different meshes are
parts of the wall (concatenated); files of one mesh at several windows are sub-windows, either
disjoint (summed) or cumulative from one start (the last is the total, differences give the
sub-windows). Sub-windows feed the batch-means uncertainty of the binned curves.
"""

import math
import re
import sys
from dataclasses import dataclass, field

import numpy as np

from .errors import PostError

# The first line of the fix's CSV files from version 2 on: `# schema: NAME VERSION`. A file without
# it is version 1 (written before the line existed); the layout of versions 1 and 2 is the same.
WEAR_SCHEMA = "erodem.wear_siem.triangles"
FIX_CSV_VERSION = 2          # the newest version of the fix's CSV files this reader knows
# ... per schema where it differs: impacts version 3 adds the column `weight` (alpha^3 per parcel)
FIX_CSV_VERSIONS = {"erodem.wear_siem.impacts": 3}
_SCHEMA_LINE = re.compile(r"#\s*schema\s*:")

COLUMNS = ("tri", "cx_m", "cy_m", "cz_m", "nx", "ny", "nz", "area_m2", "E_shear_J", "W_m3",
           "impacts", "rate_m_s", "mass_rate_kg_m2_s")
# Columns the post-processing needs (the others are ignored).
REQUIRED = ("tri", "cx_m", "cy_m", "cz_m", "area_m2", "W_m3")
# Read when present (NaN allowed); rate columns are recomputed from W, area and window.
OPTIONAL = ("impacts", "E_shear_J")
MESH_KEYS = ("mesh", "mesh_id", "meshid", "mesh_ids")
# Window ends that differ by less than this (s) are the same instant.
_TIME_TOL_S = 1e-9


class EmptyWindow(PostError):
    """A wear file whose window has not begun (written at or before window_start_s)."""


@dataclass
class Wear:
    """Per-triangle wear over one accumulation window (or the union of disjoint ones)."""
    source: str
    mesh: np.ndarray          # mesh id per triangle (str)
    tri: np.ndarray           # triangle index within its mesh
    centroid: np.ndarray      # N x 3, m
    area: np.ndarray          # m2
    W: np.ndarray             # removed volume, m3
    impacts: np.ndarray       # number of impacts (NaN when the file has no impacts column)
    E_shear: np.ndarray       # J (NaN when absent)
    window_start: float       # s
    window_end: float         # s
    duration: float           # s; window_end - window_start unless built from disjoint windows
    wall_density: float = math.nan   # kg/m3; NaN when unknown (mass rates are then NaN)
    meta: dict = field(default_factory=dict)

    def __len__(self):
        return len(self.area)

    @property
    def total_volume_rate(self):
        """Total wear rate of the whole wall, m3/s."""
        return float(np.sum(self.W) / self.duration)


def parse_number(text, what, where, allow_nan=False):
    """float(text), finite (or NaN with allow_nan); else an error naming where and what."""
    try:
        x = float(text)
    except ValueError:
        raise PostError(f"{where}: {what} = {text!r} is not a number") from None
    if not math.isfinite(x) and not (allow_nan and math.isnan(x)):
        raise PostError(f"{where}: {what} = {text!r} is not finite")
    return x


def _columns(rows, idx, names, path):
    """The used columns as float arrays: one vectorised conversion, and on failure the
    value-by-value pass that names the bad line and column."""
    try:
        table = np.array([[r[i] for i in idx] for _, r in rows], dtype=float).reshape(-1, len(idx))
        optional = np.array([n in OPTIONAL for n in names])[None, :]
        good = np.isfinite(table) | (optional & np.isnan(table))
        if np.all(good):
            return {n: table[:, k].copy() for k, n in enumerate(names)}
    except ValueError:
        pass
    data = {n: np.empty(len(rows)) for n in names}
    for j, (lineno, row) in enumerate(rows):
        for i, n in zip(idx, names):
            data[n][j] = parse_number(row[i], n, f"{path}:{lineno}", allow_nan=n in OPTIONAL)
    return data


def schema_version(line, path, schema):
    """Version of a fix CSV from its first line: N for `# schema: <schema> N` (1 <= N <=
    FIX_CSV_VERSIONS / FIX_CSV_VERSION), 1 for a file without the line; a PostError naming the
    file otherwise."""
    if not _SCHEMA_LINE.match(line.strip()):
        return 1
    words = line.strip().split(":", 1)[1].split()
    if len(words) != 2 or not words[1].isdigit():
        raise PostError(f"{path}:1: schema line {line.strip()!r} is not "
                        f"'# schema: {schema} VERSION'")
    name, version = words[0], int(words[1])
    if name != schema:
        raise PostError(f"{path}:1: schema {name!r} is not {schema!r}: not this kind of file")
    newest = FIX_CSV_VERSIONS.get(schema, FIX_CSV_VERSION)
    if not 1 <= version <= newest:
        raise PostError(f"{path}:1: {schema} version {version} is not one this erodem reads "
                        f"(1 to {newest}); update erodem")
    return version


def read_fix_csv(path, what, columns, required, schema):
    """The layout every CSV of fix wear/siem shares: from version 2 on a first line
    `# schema: <schema> <version>` (checked by schema_version), `# key = value` comment lines, a
    header row, comma-separated rows (plain numbers, no quoting). Checks that the header has the
    required columns and that the window lines exist. Returns (meta, header, rows, t0, t1)
    with rows = [(line number, fields)] and t0, t1 = window_start_s, window_end_s."""
    path = str(path)
    meta, header, header_line, rows = {}, None, 0, []
    try:
        f = open(path, encoding="utf-8", newline="")
    except OSError as e:
        raise PostError(f"{path}: cannot read {what} ({e.strerror})") from None
    with f:
        for lineno, line in enumerate(f, start=1):
            if lineno == 1:
                schema_version(line, path, schema)
            s = line.strip()
            if not s:
                continue
            if s.startswith("#"):
                body = s[1:].strip()
                if "=" in body:
                    k, v = body.split("=", 1)
                    meta[k.strip()] = v.strip()
                continue
            if header is None:
                header, header_line = [h.strip() for h in s.split(",")], lineno
                continue
            rows.append((lineno, s.split(",")))
    if header is None:
        raise PostError(f"{path}: no header row (expected: {','.join(columns)})")
    missing = [c for c in required if c not in header]
    if missing:
        raise PostError(f"{path}:{header_line}: header lacks column(s) {', '.join(missing)} "
                        f"(expected: {','.join(columns)})")
    for key in ("window_start_s", "window_end_s"):
        if key not in meta:
            raise PostError(f"{path}: no '# {key} = ...' comment line (the window, s)")
    t0 = parse_number(meta["window_start_s"], "window_start_s", path)
    t1 = parse_number(meta["window_end_s"], "window_end_s", path)
    return meta, header, rows, t0, t1


def read_wear_csv(path):
    """Read one wear CSV; errors name the file, line and column."""
    path = str(path)
    meta, header, rows, t0, t1 = read_fix_csv(path, "wear file", COLUMNS, REQUIRED, WEAR_SCHEMA)
    if not t1 > t0:
        raise EmptyWindow(f"{path}: window_end_s = {t1} must be greater than window_start_s = {t0}")
    rho = math.nan
    if meta.get("wall_density_kg_m3", "nan").lower() not in ("", "nan", "none"):
        rho = parse_number(meta["wall_density_kg_m3"], "wall_density_kg_m3", path)
        if rho <= 0:
            raise PostError(f"{path}: wall_density_kg_m3 = {rho} must be positive")
    mesh = next((meta[k] for k in MESH_KEYS if k in meta), "mesh")

    col = {name: i for i, name in enumerate(header)}
    used = [c for c in REQUIRED + OPTIONAL if c in col]
    for lineno, row in rows:
        if len(row) != len(header):
            raise PostError(f"{path}:{lineno}: {len(row)} fields, the header has {len(header)}")
    data = _columns(rows, [col[name] for name in used], used, path)
    if len(rows) == 0:
        raise PostError(f"{path}: no triangle rows after the header")
    if np.any(data["area_m2"] <= 0):
        j = int(np.argmax(data["area_m2"] <= 0))
        raise PostError(f"{path}:{rows[j][0]}: area_m2 = {data['area_m2'][j]} must be positive")
    if np.any(data["W_m3"] < 0):
        j = int(np.argmax(data["W_m3"] < 0))
        raise PostError(f"{path}:{rows[j][0]}: W_m3 = {data['W_m3'][j]} must not be negative")
    nan = np.full(len(rows), np.nan)
    return Wear(source=path, mesh=np.full(len(rows), mesh, dtype=object),
                tri=data["tri"].astype(np.int64),
                centroid=np.column_stack([data["cx_m"], data["cy_m"], data["cz_m"]]),
                area=data["area_m2"], W=data["W_m3"], impacts=data.get("impacts", nan),
                E_shear=data.get("E_shear_J", nan), window_start=t0, window_end=t1,
                duration=t1 - t0, wall_density=rho, meta=meta)


def _concat(parts, source):
    """Join files of one window (different meshes) into one Wear."""
    meshes = [p.mesh[0] for p in parts]
    if len(set(meshes)) != len(meshes):
        dup = sorted({m for m in meshes if meshes.count(m) > 1})
        raise PostError(f"{source}: mesh '{dup[0]}' appears twice for the window "
                        f"[{parts[0].window_start}, {parts[0].window_end}] s: "
                        f"{', '.join(p.source for p in parts if p.mesh[0] == dup[0])}")
    rhos = {p.wall_density for p in parts if not math.isnan(p.wall_density)}
    if len(rhos) > 1:
        raise PostError(f"{source}: files disagree on wall_density_kg_m3: {sorted(rhos)}")
    cat = lambda attr: np.concatenate([getattr(p, attr) for p in parts])
    return Wear(source=", ".join(p.source for p in parts), mesh=cat("mesh"), tri=cat("tri"),
                centroid=np.vstack([p.centroid for p in parts]), area=cat("area"), W=cat("W"),
                impacts=cat("impacts"), E_shear=cat("E_shear"),
                window_start=parts[0].window_start, window_end=parts[0].window_end,
                duration=parts[0].duration, wall_density=rhos.pop() if rhos else math.nan,
                meta=dict(parts[0].meta))


def _same_triangles(a, b):
    if len(a) != len(b) or np.any(a.mesh != b.mesh) or np.any(a.tri != b.tri):
        raise PostError(f"{a.source} and {b.source}: different triangle sets; sub-window files "
                        "of one run must list the same meshes and triangles in the same order")


def _with(base, W, impacts, E, t0, t1, duration):
    return Wear(source=base.source, mesh=base.mesh, tri=base.tri, centroid=base.centroid,
                area=base.area, W=W, impacts=impacts, E_shear=E, window_start=t0,
                window_end=t1, duration=duration, wall_density=base.wall_density, meta=base.meta)


def assemble(wears):
    """Join the wear files of one run: returns (total, sub_windows).

    total is the wear over the whole accumulated time; sub_windows the list of per-window wear
    (empty when there is only one window), used for batch means.
    """
    if not wears:
        raise PostError("no wear files given")
    windows = {}
    for w in wears:
        key = (round(w.window_start / _TIME_TOL_S), round(w.window_end / _TIME_TOL_S))
        windows.setdefault(key, []).append(w)
    sets = [_concat(sorted(ws, key=lambda w: str(w.mesh[0])), "wear files")
            for _, ws in sorted(windows.items())]
    for s in sets[1:]:
        _same_triangles(sets[0], s)
    if len(sets) == 1:
        return sets[0], []
    starts = [s.window_start for s in sets]
    if max(starts) - min(starts) < _TIME_TOL_S:
        # Cumulative files from one start: the last one is the total; differences are sub-windows.
        subs = [sets[0]]
        for prev, cur in zip(sets, sets[1:]):
            dW = cur.W - prev.W
            if np.any(dW < -1e-12 * max(1e-300, float(np.max(cur.W)))):
                raise PostError(f"{cur.source}: W decreases from the earlier cumulative file "
                                f"{prev.source}; cumulative windows must only grow")
            subs.append(_with(cur, np.maximum(dW, 0.0), cur.impacts - prev.impacts,
                              cur.E_shear - prev.E_shear, prev.window_end, cur.window_end,
                              cur.window_end - prev.window_end))
        return sets[-1], subs
    for prev, cur in zip(sets, sets[1:]):
        if cur.window_start < prev.window_end - _TIME_TOL_S:
            raise PostError(f"{prev.source} [{prev.window_start}, {prev.window_end}] s and "
                            f"{cur.source} [{cur.window_start}, {cur.window_end}] s overlap; "
                            "give disjoint sub-windows or cumulative files with one start")
    total = _with(sets[0], sum(s.W for s in sets), sum(s.impacts for s in sets),
                  sum(s.E_shear for s in sets), sets[0].window_start, sets[-1].window_end,
                  sum(s.duration for s in sets))
    total.source = ", ".join(s.source for s in sets)
    return total, sets


def read_run(paths, skip_empty_windows=False):
    """Read and assemble the wear files of one run.

    With skip_empty_windows (a case directory's dem/wear_*.csv, where the fix may have dumped
    before its accumulation window began), files with window_end_s <= window_start_s are left
    out with a note on stderr; given explicitly, such a file is an error.
    """
    wears = []
    for p in paths:
        try:
            wears.append(read_wear_csv(p))
        except EmptyWindow as e:
            if not skip_empty_windows:
                raise
            print(f"erodem.post: note: skipped {e}", file=sys.stderr)
    if not wears:
        raise PostError(f"{paths[0]}...: no wear file with a non-empty accumulation window")
    return assemble(wears)
