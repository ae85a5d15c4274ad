"""mesh stage: OpenFOAM case foam/ (system, constant, 0), blockMesh + checkMesh, STL + bend.json.

Outputs: foam/constant/polyMesh/*, geometry/{wall,inlet,outlet}.stl (triangulated from the
OpenFOAM boundary, metres), geometry/bend.json (also copied to foam/constant/erodem_bend.json for
foam2h5).
"""
import os
import re
import shutil

from . import blockmesh, foam_dicts
from .bend import Bend
from .errors import CaseError
from .foam_run import run_tool
from .polymesh import PolyMesh, write_stl

STL_PATCHES = {"wall": "walls", "inlet": "inlet", "outlet": "outlet"}  # file stem -> patch
FLOAT = r"([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)"


def parse_check_mesh(log_path):
    text = open(log_path, encoding="utf-8", errors="replace").read()
    def num(pattern):
        m = re.search(pattern, text)
        return float(m.group(1)) if m else None
    failed = [l.strip() for l in text.splitlines() if l.lstrip().startswith("***")]
    return {
        "mesh_ok": "Mesh OK." in text,
        "failed_checks": failed,
        "cells": int(num(r"cells:\s+(\d+)") or 0),
        "max_non_orthogonality_deg": num(r"non-orthogonality Max:\s+" + FLOAT),
        "max_skewness": num(r"Max skewness = " + FLOAT),
        "max_aspect_ratio": num(r"Max aspect ratio = " + FLOAT),
        "volume_m3": num(r"Total volume = " + FLOAT),
    }


def run(case_dir, v, options, printer):
    foam = os.path.join(case_dir, "foam")
    logs = os.path.join(case_dir, "logs")
    geo = os.path.join(case_dir, "geometry")
    mp = blockmesh.plan(v)
    if os.path.isdir(foam):
        shutil.rmtree(foam)  # a new mesh invalidates every solution in the case
    foam_dicts.write_case(foam, v, blockmesh.block_mesh_dict(mp))
    printer(f"  mesh: {mp.n_cells} cells = {mp.cells_per_section} per section x {mp.n_axial} "
            f"axial ({mp.n_inlet} inlet leg, {mp.n_segments}x{mp.n_per_segment} bend, "
            f"{mp.n_outlet} outlet leg)")
    run_tool(["blockMesh"], foam, os.path.join(logs, "blockMesh.log"))
    log = os.path.join(logs, "checkMesh.log")
    run_tool(["checkMesh"], foam, log)
    check = parse_check_mesh(log)
    if not check["mesh_ok"]:
        raise CaseError(f"checkMesh did not report 'Mesh OK' ({'; '.join(check['failed_checks'])});"
                        f" see {log}")
    printer(f"  checkMesh: Mesh OK, {check['cells']} cells, max non-orthogonality "
            f"{check['max_non_orthogonality_deg']:.1f} deg, max skewness "
            f"{check['max_skewness']:.2f}, max aspect ratio {check['max_aspect_ratio']:.0f}")
    printer(f"  wall cell {mp.wall_cell * 1e3:.3f} mm, radial growth {mp.radial_growth:.3f}; "
            f"Re = {mp.reynolds:.3g}, Blasius u_tau = {mp.u_tau:.3f} m/s -> estimated "
            f"first-cell-centre y+ {mp.y_plus_range[0]:.1f}..{mp.y_plus_range[1]:.1f} "
            f"(target {v['mesh.y_plus']:g})")
    for note in mp.notes:
        printer(f"  note: {note}")

    os.makedirs(geo, exist_ok=True)
    mesh = PolyMesh(foam)
    n_tris = {}
    for stem, patch in STL_PATCHES.items():
        tris = mesh.patch_triangles(patch)
        write_stl(os.path.join(geo, f"{stem}.stl"), stem, mesh.points, tris)
        n_tris[stem] = len(tris)
    bend = Bend.from_params(v)
    bend.write_description(os.path.join(geo, "bend.json"))
    shutil.copyfile(os.path.join(geo, "bend.json"),
                    os.path.join(foam, "constant", "erodem_bend.json"))
    printer(f"  geometry/: wall.stl {n_tris['wall']}, inlet.stl {n_tris['inlet']}, outlet.stl "
            f"{n_tris['outlet']} triangles; bend.json")
    return {
        "stage": "mesh",
        "cells": check["cells"],
        "planned_cells": mp.n_cells,
        "checkmesh": check,
        "wall_cell_m": mp.wall_cell,
        "radial_growth": mp.radial_growth,
        "reynolds": mp.reynolds,
        "u_tau_blasius_m_per_s": mp.u_tau,
        "y_plus_estimate": list(mp.y_plus_range),
        "stl_triangles": n_tris,
        "notes": mp.notes,
    }
