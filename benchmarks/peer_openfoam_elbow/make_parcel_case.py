#!/usr/bin/python3
"""The OpenFOAM parcel peer on an erodem gas case: writes an icoUncoupledKinematicParcelFoam case
that tracks one parcel per real sand particle through the erodem case's own solved gas field
(its foam/ mesh and final simpleFoam U), with the erodem case's sand, feed, injection speed,
restitution and gravity (README.md here says what the peer is and what differs from erodem).

  make_parcel_case.py GAS_CASE OUT_DIR --end T [--dt 5e-5] [--max-co 0.3] [--finnie-p 1e9]

GAS_CASE: a solved erodem case (erodem-case run --until cfd), e.g. of the elbow90 template.
OUT_DIR is replaced. Run the case with `icoUncoupledKinematicParcelFoam -case OUT_DIR`
(WM_PROJECT_DIR=/usr/share/openfoam).
"""
import argparse
import math
import os
import re
import shutil
import sys
import tomllib

HEADER = """FoamFile
{{
    version     2.0;
    format      ascii;
    class       {cls};
    location    "{loc}";
    object      {obj};
}}
// Written by benchmarks/peer_openfoam_elbow/make_parcel_case.py from an erodem case.
"""


def foam_file(path, obj, body, cls="dictionary", loc="system"):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(HEADER.format(cls=cls, loc=loc, obj=obj) + body)


def vec(v):
    return "(" + " ".join(f"{x:.10g}" for x in v) + ")"


def latest_time(foam):
    times = [d for d in os.listdir(foam) if re.fullmatch(r"[0-9.eE+-]+", d) and
             os.path.isfile(os.path.join(foam, d, "U"))]
    times = [t for t in times if float(t) > 0]
    if not times:
        sys.exit(f"make_parcel_case: no solved U in {foam} (run erodem-case run CASE --until cfd)")
    return max(times, key=float)


def cloud_properties(c, inlet_normal, end, max_co, finnie_p):
    p = c["particles"]
    d, rho_p, mdot = p["diameter"], p["density"], p["mass_flow"]
    m_p = rho_p * math.pi / 6.0 * d ** 3
    u0 = [p["velocity"] * n for n in inlet_normal]
    e = c["dem"]["restitution"]
    return f"""
solution
{{
    active          true;
    coupled         false;          // one-way: the gas field is frozen, as in erodem
    transient       yes;
    cellValueSourceCorrection off;
    maxCo           {max_co:g};            // parcels sub-step so that a sub-step crosses <= maxCo of a cell

    interpolationSchemes
    {{
        rho             cell;
        U               cellPoint;
        mu              cell;
    }}

    integrationSchemes
    {{
        U               Euler;
    }}
}}

constantProperties
{{
    rho0            {rho_p:g};
}}

subModels
{{
    particleForces
    {{
        sphereDrag;
        gravity;
    }}

    injectionModels
    {{
        inlet
        {{
            type            patchInjection;
            patch           inlet;      // area-uniform random points on the inlet
            SOI             0;
            duration        {end:g};
            massTotal       {mdot * end:.10g};      // {mdot:g} kg/s over the run
            parcelBasisType mass;
            parcelsPerSecond {round(mdot / m_p)};   // one parcel per real particle
            minParticlesPerParcel 1e-6; // v1912's default 1 would hold parcels back and merge them
            U0              {vec(u0)};  // erodem's particles.velocity along the inlet normal
            flowRateProfile constant 1;
            sizeDistribution
            {{
                type        fixedValue;
                fixedValueDistribution {{ value {d:g}; }}
            }}
        }}
    }}

    dispersionModel none;
    patchInteractionModel localInteraction;
    localInteractionCoeffs
    {{
        patches
        (
            walls  {{ type rebound; e {e:g}; mu 0.0; }}   // restitution rebound, no contact resolved
            inlet  {{ type escape; }}
            outlet {{ type escape; }}
        );
    }}
    surfaceFilmModel none;
    stochasticCollisionModel none;
    collisionModel  none;           // the solver's cloud is a colliding type: switched off
}}

cloudFunctions
{{
    erosion
    {{
        type            particleErosion;    // Finnie, per wall face
        patches         (walls);
        p               {finnie_p:g};
        psi             2.0;
        K               2.0;
    }}
}}
"""


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("gas")
    ap.add_argument("out")
    ap.add_argument("--end", type=float, required=True, help="simulated time [s]")
    ap.add_argument("--dt", type=float, default=5e-5, help="carrier step [s] (the peer's)")
    ap.add_argument("--max-co", type=float, default=0.3)
    ap.add_argument("--finnie-p", type=float, default=1e9)
    a = ap.parse_args()
    gas = os.path.abspath(a.gas)
    with open(os.path.join(gas, "case.toml"), "rb") as f:
        c = tomllib.load(f)
    foam = os.path.join(gas, "foam")
    t = latest_time(foam)
    # the inlet leg's direction is the flow's: erodem's frame has it along +x (docs/case_geometry.md)
    inlet_normal = (1.0, 0.0, 0.0)
    out = os.path.abspath(a.out)
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(os.path.join(out, "constant"))
    os.symlink(os.path.join(os.path.realpath(foam), "constant", "polyMesh"),
               os.path.join(out, "constant", "polyMesh"))
    os.makedirs(os.path.join(out, "0"))
    with open(os.path.join(foam, t, "U")) as f:
        u = re.sub(r'location\s+"[^"]*";', 'location    "0";', f.read(), count=1)
    with open(os.path.join(out, "0", "U"), "w") as f:
        f.write(u)
    g = c["geometry"]["gravity"]
    rho, mu = c["gas"]["density"], c["gas"]["viscosity"]
    foam_file(os.path.join(out, "constant", "g"), "g",
              f"\ndimensions      [0 1 -2 0 0 0 0];\nvalue           {vec(g)};\n",
              cls="uniformDimensionedVectorField", loc="constant")
    foam_file(os.path.join(out, "constant", "transportProperties"), "transportProperties",
              f"\ntransportModel  Newtonian;\nnu              {mu / rho:.10g};\n"
              f"rhoInf          {rho:g};\n", loc="constant")
    foam_file(os.path.join(out, "constant", "turbulenceProperties"), "turbulenceProperties",
              "\nsimulationType  laminar;   // the frozen mean field only (no dispersion)\n",
              loc="constant")
    foam_file(os.path.join(out, "constant", "kinematicCloudProperties"), "kinematicCloudProperties",
              cloud_properties(c, inlet_normal, a.end, a.max_co, a.finnie_p), loc="constant")
    n_steps = round(a.end / a.dt)
    foam_file(os.path.join(out, "system", "controlDict"), "controlDict", f"""
application     icoUncoupledKinematicParcelFoam;
startFrom       startTime;
startTime       0;
stopAt          endTime;
endTime         {n_steps * a.dt:.10g};
deltaT          {a.dt:g};
writeControl    timeStep;
writeInterval   {n_steps};
purgeWrite      0;
writeFormat     ascii;
writePrecision  8;
writeCompression off;
timeFormat      general;
timePrecision   8;
runTimeModifiable false;
""")
    foam_file(os.path.join(out, "system", "fvSchemes"), "fvSchemes", """
ddtSchemes      { default Euler; }      // transient tracking needs a transient ddt scheme
gradSchemes     { default Gauss linear; }
divSchemes      { default none; }
laplacianSchemes { default Gauss linear corrected; }
interpolationSchemes { default linear; }
snGradSchemes   { default corrected; }
""")
    foam_file(os.path.join(out, "system", "fvSolution"), "fvSolution", "\nsolvers { }\n")
    print(f"{out}: gas field of {gas} at iteration {t}, {n_steps} steps of {a.dt:g} s")


if __name__ == "__main__":
    main()
