#!/usr/bin/python3
"""SIEM against LIGGGHTS' built-in Finnie wear on the same wall and the same impacts (issue 4).

Reads a dem stage run made with `dem.finnie > 0`: the SIEM wear CSV of the window and the two wall
VTK dumps at the window's ends (Finnie's `wear` accumulates from t = 0, so the window is their
difference), writes the Finnie window as a wear CSV, and plots both extrados curves normalised
(the two laws have different units and constants: compare where, not how much) with
erodem-compare. Usage (from the repository, which holds the package roots cases/ and
flowfield_export/): PYTHONPATH=cases:flowfield_export cases/ubend/siem_vs_finnie.py CASE_DIR OUT_DIR
"""
import glob
import os
import subprocess
import sys

import numpy as np

here = os.path.dirname(os.path.abspath(__file__))
from erodem.post.vtkdump import read_vtk_dump
from erodem.post.wearfile import read_wear_csv


def step_of(path):
    return int(os.path.basename(path).split("_")[1].split(".")[0])


def main(case, out):
    dem = os.path.join(case, "dem")
    csvs = sorted(glob.glob(os.path.join(dem, "wear_*.csv")), key=step_of)
    siem = read_wear_csv(csvs[-1])
    dumps = {step_of(p): p for p in glob.glob(os.path.join(dem, "wall_*.vtk"))}
    end = max(dumps)
    # the dump closest to the window start (dumps and window share the output interval)
    dt = siem.window_end / end
    start = min(dumps, key=lambda s: abs(s * dt - siem.window_start))
    a = read_vtk_dump(dumps[start], "wear", "depth", window=(0.0, start * dt))
    b = read_vtk_dump(dumps[end], "wear", "depth", window=(0.0, end * dt))
    order_a = np.lexsort(np.round(a.centroid, 9).T)
    order_b = np.lexsort(np.round(b.centroid, 9).T)
    assert np.allclose(a.centroid[order_a], b.centroid[order_b]), "dumps of different meshes"
    w = b.W[order_b] - a.W[order_a]
    c, area = b.centroid[order_b], b.area[order_b]
    os.makedirs(out, exist_ok=True)
    finnie_csv = os.path.join(out, "finnie_window.csv")
    t0, t1 = start * dt, end * dt
    with open(finnie_csv, "w") as f:
        f.write("# LIGGGHTS wear finnie over the SIEM window, from wall VTK dumps "
                f"{os.path.basename(dumps[start])} and {os.path.basename(dumps[end])}\n")
        f.write(f"# mesh = wall\n# window_start_s = {t0!r}\n# window_end_s = {t1!r}\n")
        f.write("# units: W = finnie wear depth x area [m3 for k_finnie in 1/Pa]\n")
        f.write("tri,cx_m,cy_m,cz_m,nx,ny,nz,area_m2,E_shear_J,W_m3,impacts,rate_m_s,"
                "mass_rate_kg_m2_s\n")
        for i in range(len(w)):
            rate = w[i] / (area[i] * (t1 - t0))
            f.write(f"{i},{c[i,0]!r},{c[i,1]!r},{c[i,2]!r},0,0,0,{area[i]!r},0,{w[i]!r},0,"
                    f"{rate!r},0\n")
    bin_dir = os.environ.get("ERODEM_BIN", os.path.join(here, "..", "..", "build", "bin"))
    subprocess.run([os.path.join(bin_dir, "erodem-compare"), "--normalize",
                    "--bend", os.path.join(case, "geometry", "bend.json"),
                    "--run", "SIEM (fix wear/siem)", csvs[-1],
                    "--run", "Finnie (LIGGGHTS wear finnie)", finnie_csv,
                    "--out", out, "--name", "siem_vs_finnie",
                    "--title", "SIEM vs Finnie, same impacts (normalised)"], check=True)


if __name__ == "__main__":
    if len(sys.argv) != 3 or sys.argv[1] in ("-h", "--help"):
        print(__doc__)
        sys.exit(0 if len(sys.argv) > 1 and sys.argv[1] in ("-h", "--help") else 2)
    main(sys.argv[1], sys.argv[2])
