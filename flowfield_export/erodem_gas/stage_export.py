"""export stage: foam2h5 writes field.h5 from the solved case, then a short summary.

foam2h5 is looked up in $ERODEM_BIN (the erodem-case wrapper sets it to its own build/bin).
"""
import os
import subprocess

from .errors import CaseError
from .foam_run import foam_env, run_tool


def bin_dir():
    d = os.environ.get("ERODEM_BIN")
    if not d:
        raise CaseError("ERODEM_BIN is not set; run erodem-case from build/bin or set ERODEM_BIN")
    return d


def run(case_dir, v, options, printer):
    exe = os.path.join(bin_dir(), "foam2h5")
    if not os.access(exe, os.X_OK):
        raise CaseError(f"foam2h5 not found in {bin_dir()}; build erodem first "
                        f"(cmake --build build)")
    out = os.path.join(case_dir, "field.h5")
    run_tool([exe, os.path.join(case_dir, "foam"), "-o", out], case_dir,
             os.path.join(case_dir, "logs", "foam2h5.log"))
    if not os.path.isfile(out):
        raise CaseError(f"foam2h5 reported success but wrote no {out}")
    size = os.path.getsize(out)
    summary = subprocess.run([exe, "--summary", out], env=foam_env(), capture_output=True,
                             text=True)
    if summary.returncode == 0 and summary.stdout.strip():
        for line in summary.stdout.strip().splitlines():
            printer("  " + line)
    else:
        printer(f"  export: {out} ({size / 1e6:.1f} MB)")
    return {"stage": "export", "field": "field.h5", "bytes": size}
