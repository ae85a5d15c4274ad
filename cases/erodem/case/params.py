"""Case parameters: one declaration per key (name, type, default, units, allowed range, help).

The declarations drive reading case.toml, `--set key=value`, range checks, the error texts and the
parameter table printed by `erodem-case params` (docs/erodem_case.md lists the same table).
A case.toml is a commented TOML file copied from a template; `--set` edits values in place so the
template's comments survive.
"""
import math
import re
import tomllib
from dataclasses import dataclass
from typing import Any, Callable, Optional

# A user-facing error: printed as one line, exit status 1. The gas stages raise the same type.
from erodem_gas.errors import CaseError


@dataclass(frozen=True)
class Param:
    key: str            # dotted: section.name
    kind: str           # float | int | vec2 | vec3 | choice (a word)
    default: Any
    units: str
    allowed: str        # human-readable range, used in error messages
    check: Callable[[Any], bool]
    help: str


def _positive(v):
    return v > 0


def _param(key, kind, default, units, allowed, check, help_):
    return Param(key, kind, default, units, allowed, check, help_)


PARAMS = [
    # geometry (frame: docs/case_geometry.md)
    _param("geometry.diameter", "float", 0.041, "m", "> 0", _positive, "pipe inner diameter D"),
    _param("geometry.r_over_d", "float", 3.25, "-", "> 0.75", lambda v: v > 0.75,
           "bend radius (to the pipe axis) over D"),
    _param("geometry.bend_angle", "float", 180.0, "deg", "0 < angle <= 180",
           lambda v: 0 < v <= 180, "bend angle"),
    _param("geometry.inlet_length", "float", 0.82, "m", "> 0", _positive,
           "straight leg before the bend"),
    _param("geometry.outlet_length", "float", 0.82, "m", "> 0", _positive,
           "straight leg after the bend"),
    _param("geometry.gravity", "vec3", [0.0, 0.0, -9.81], "m/s^2", "3 finite numbers",
           lambda v: all(math.isfinite(c) for c in v),
           "gravity in the case frame (sets the bend's orientation; not used by the gas solve)"),
    # gas
    _param("gas.density", "float", 1.225, "kg/m^3", "> 0", _positive, "gas density rho"),
    _param("gas.viscosity", "float", 1.7894e-5, "Pa s", "> 0", _positive,
           "gas dynamic viscosity mu"),
    _param("gas.velocity", "float", 30.48, "m/s", "> 0", _positive,
           "uniform inlet (bulk) velocity"),
    _param("gas.turbulence_intensity", "float", 0.05, "-", "0 < I < 1", lambda v: 0 < v < 1,
           "inlet turbulence intensity (k = 1.5 (I U)^2)"),
    _param("gas.mixing_length_over_d", "float", 0.07, "-", "0 < l/D <= 1", lambda v: 0 < v <= 1,
           "inlet mixing length over D (sets epsilon at the inlet)"),
    # mesh
    _param("mesh.scale", "float", 1.0, "-", "0.1 <= scale <= 4", lambda v: 0.1 <= v <= 4,
           "multiplies the cell counts in every direction"),
    _param("mesh.cells_around", "int", 32, "-", "8 <= n <= 400", lambda v: 8 <= v <= 400,
           "cells around the circumference at scale 1 (rounded to a multiple of 4)"),
    _param("mesh.cells_radial", "int", 8, "-", "2 <= n <= 100", lambda v: 2 <= v <= 100,
           "cells from the core square to the wall at scale 1"),
    _param("mesh.bend_cell_angle", "float", 3.0, "deg", "0.1 <= angle <= 15",
           lambda v: 0.1 <= v <= 15, "axial cell size in the bend at scale 1"),
    _param("mesh.leg_cell_length", "float", 0.4, "D", "0.02 <= l <= 5", lambda v: 0.02 <= v <= 5,
           "mean axial cell length in the legs at scale 1, in diameters"),
    _param("mesh.y_plus", "float", 30.0, "-", "1 <= y+ <= 300", lambda v: 1 <= v <= 300,
           "target y+ of the first wall-cell centre (Blasius friction velocity)"),
    _param("mesh.max_growth", "float", 1.3, "-", "1 <= g <= 2", lambda v: 1 <= v <= 2,
           "largest radial cell-to-cell growth ratio (caps the wall grading on coarse meshes)"),
    _param("mesh.segment_angle", "float", 6.0, "deg", "1 <= angle <= 45", lambda v: 1 <= v <= 45,
           "largest bend angle covered by one block layer (arc edges)"),
    # cfd
    _param("cfd.max_iterations", "int", 2000, "-", "1 <= n <= 100000",
           lambda v: 1 <= v <= 100000, "SIMPLE iteration cap"),
    _param("cfd.residual_p", "float", 1e-4, "-", "0 < r < 1", lambda v: 0 < v < 1,
           "target initial residual of p"),
    _param("cfd.residual_others", "float", 1e-5, "-", "0 < r < 1", lambda v: 0 < v < 1,
           "target initial residual of U, k, epsilon"),
    _param("cfd.report_every", "int", 50, "iterations", ">= 1", lambda v: v >= 1,
           "print residuals every this many iterations"),
    # wall (remaining wall life in the post stage, docs/post.md)
    _param("wall.thickness", "float", 3e-3, "m", "> 0", _positive,
           "wall thickness for the remaining wall life (paper: not given; 3 mm, a thin conveying "
           "pipe)"),
    _param("wall.allowed_loss", "float", 0.5, "-", "0 < f <= 1", lambda v: 0 < v <= 1,
           "fraction of the thickness that may be lost before the wall counts as worn through"),
]
# [particles] and [dem]: the dem stage's keys (dem_params.py)
from .dem_params import DEM_PARAMS  # noqa: E402
PARAMS += [_param(*p) for p in DEM_PARAMS]
PARAM_BY_KEY = {p.key: p for p in PARAMS}


def _coerce(param: Param, value: Any) -> Any:
    """Converts a TOML value to the parameter's type; raises CaseError naming the key."""
    def bad(what):
        return CaseError(f"{param.key} = {value!r}: {what}; allowed: {param.allowed} "
                         f"({param.kind}, {param.units})")
    if param.kind == "float":
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise bad("not a number")
        value = float(value)
        if not math.isfinite(value):
            raise bad("not finite")
    elif param.kind == "int":
        if isinstance(value, bool) or not isinstance(value, int):
            if isinstance(value, float) and value.is_integer():
                value = int(value)
            else:
                raise bad("not an integer")
    elif param.kind in ("vec2", "vec3"):
        n = int(param.kind[-1])
        if not (isinstance(value, list) and len(value) == n and
                all(isinstance(c, (int, float)) and not isinstance(c, bool) for c in value)):
            raise bad(f"not a list of {n} numbers")
        value = [float(c) for c in value]
    elif param.kind == "choice":
        if not isinstance(value, str):
            raise bad("not a word")
    if not param.check(value):
        raise bad("out of range")
    return value


def validate(raw: dict, source: str) -> dict:
    """Flat {dotted key: value} from a parsed case.toml, defaults filled in, every value checked."""
    values = {}
    for section, entries in raw.items():
        if not isinstance(entries, dict):
            raise CaseError(f"{source}: '{section}' is not a [section]; sections: "
                            + ", ".join(sorted({p.key.split('.')[0] for p in PARAMS})))
        for name, value in entries.items():
            key = f"{section}.{name}"
            if key not in PARAM_BY_KEY:
                raise CaseError(f"{source}: unknown parameter '{key}'; "
                                f"known: {', '.join(known_keys(section))}")
            values[key] = _coerce(PARAM_BY_KEY[key], value)
    for p in PARAMS:
        values.setdefault(p.key, p.default)
    return values


def known_keys(section: Optional[str] = None):
    keys = [p.key for p in PARAMS if section is None or p.key.startswith(section + ".")]
    return keys or [p.key for p in PARAMS]


def load_case(path) -> dict:
    try:
        text = open(path, encoding="utf-8").read()
    except OSError as e:
        raise CaseError(f"cannot read case file {path}: {e.strerror}")
    try:
        raw = tomllib.loads(text)
    except tomllib.TOMLDecodeError as e:
        raise CaseError(f"{path}: not valid TOML: {e}")
    return validate(raw, str(path))


def toml_value(kind: str, value: Any) -> str:
    if kind in ("vec2", "vec3"):
        return "[" + ", ".join(repr(float(c)) for c in value) + "]"
    if kind == "choice":
        return '"' + value + '"'
    return repr(value)


def parse_set(assignment: str):
    """'section.name=value' -> (key, coerced value); the value is read as a TOML value."""
    if "=" not in assignment:
        raise CaseError(f"--set '{assignment}': expected key=value, e.g. geometry.r_over_d=1.5")
    key, text = (s.strip() for s in assignment.split("=", 1))
    if key not in PARAM_BY_KEY:
        raise CaseError(f"--set: unknown parameter '{key}'; known: {', '.join(known_keys())}")
    param = PARAM_BY_KEY[key]
    if param.kind in ("vec2", "vec3") and not text.startswith("["):
        text = f"[{text}]"
    if param.kind == "choice" and not text.startswith(('"', "'")):
        text = f'"{text}"'   # --set particles.shape=prolate
    try:
        value = tomllib.loads(f"v = {text}")["v"]
    except tomllib.TOMLDecodeError:
        raise CaseError(f"--set {key}={text}: not a value; allowed: {param.allowed} "
                        f"({param.kind}, {param.units})")
    return key, _coerce(param, value)


_SECTION = re.compile(r"^\s*\[([A-Za-z0-9_]+)\]\s*(#.*)?$")


def apply_sets(text: str, sets: dict) -> str:
    """Replaces the values of `sets` ({key: value}) in TOML text, keeping comments and layout.

    Only the simple `name = value  # comment` lines that our templates use are edited; a key that
    the text lacks is appended to its section (the section is added if missing)."""
    lines = text.splitlines()
    section = None
    done = set()
    for i, line in enumerate(lines):
        m = _SECTION.match(line)
        if m:
            section = m.group(1)
            continue
        m = re.match(r"^(\s*)([A-Za-z0-9_]+)(\s*=\s*)([^#]*?)(\s*#.*)?$", line)
        if not m or section is None:
            continue
        key = f"{section}.{m.group(2)}"
        if key in sets:
            kind = PARAM_BY_KEY[key].kind
            lines[i] = (m.group(1) + m.group(2) + m.group(3) + toml_value(kind, sets[key])
                        + (m.group(5) or ""))
            done.add(key)
    for key in sets:
        if key in done:
            continue
        sec, name = key.split(".")
        line = f"{name} = {toml_value(PARAM_BY_KEY[key].kind, sets[key])}  # set by --set"
        idx = next((i for i, l in enumerate(lines)
                    if (m := _SECTION.match(l)) and m.group(1) == sec), None)
        if idx is None:
            lines += ["", f"[{sec}]", line]
        else:
            j = idx + 1
            while j < len(lines) and not _SECTION.match(lines[j]):
                j += 1
            while j > idx + 1 and not lines[j - 1].strip():
                j -= 1
            lines.insert(j, line)
    return "\n".join(lines) + "\n"


def params_table() -> str:
    """Markdown table of every parameter (docs/erodem_case.md carries a copy)."""
    rows = ["| key | default | units | allowed | meaning |", "|---|---|---|---|---|"]
    for p in PARAMS:
        rows.append(f"| `{p.key}` | {toml_value(p.kind, p.default)} | {p.units} | {p.allowed} "
                    f"| {p.help} |")
    return "\n".join(rows)
