"""post stage: the wear post-processing of erodem.post (docs/post.md) on the case.

Reads DIR/geometry/bend.json and DIR/dem/wear_*.csv (the cumulative files of fix wear/siem) and
writes DIR/post/: wear_vs_angle.csv/.png (extrados band and whole circumference against bend
angle), wear_legs.csv, wear_along_pipe.png, wall_map.csv/.png, peaks.csv, summary.json, and,
with the case's particle mass flow, the penetration per mass of sand (m/kg: rate / mass flow,
wear_per_mass_vs_angle.png), the measure of the elbow validation that does not depend on how
much sand a run feeds; and the remaining wall life at [wall] thickness and allowed_loss
(post/wall_life.json/.csv; relative, the flow pressure being uncalibrated) with the wall
coloured by life (post/wall_life_map.png, and post/wall_life.vtk on geometry/wall.stl).
"""
import os

from .params import CaseError


def run(case_dir, v, options, printer):
    os.environ.setdefault("MPLBACKEND", "Agg")  # before erodem.post imports matplotlib
    from erodem.post import InputError
    from erodem.post.post import post_case, summary_text
    try:
        s = post_case(case_dir, mass_flow=v["particles.mass_flow"],
                      wall_thickness=v["wall.thickness"], allowed_loss=v["wall.allowed_loss"],
                      life_optional=True)
    except InputError as e:
        raise CaseError(f"post: {e}")
    for line in summary_text(s).splitlines():
        printer("  " + line)
    out = os.path.join(case_dir, "post")
    printer(f"  extrados wear curve: {os.path.join(out, 'wear_vs_angle.png')}")
    printer(f"  wall map:            {os.path.join(out, 'wall_map.png')}")
    for kind, name in sorted((s.get("wall_life") or {}).get("map", {}).items()):
        if kind in ("png", "vtk"):
            printer(f"  wall life map ({kind}): {os.path.join(out, name)}")
    return {"stage": "post", "out": "post", "total_wear_rate_m3_s": s["total_wear_rate_m3_s"],
            "peaks": s["peaks"]}
