"""The environment every erodem process that runs OpenFOAM or MPI needs - the one definition.

Debian's OpenFOAM binaries find etc/controlDict through WM_PROJECT_DIR; OpenMPI refuses to run as
root without the two ALLOW flags, needs its single-copy mechanism off in containers that lack it
(DESIGN.md), and oversubscription so that N ranks may run on fewer cores. Each value is a
default: a value already in the environment wins. scripts/env.sh exports the same values for
shells (tests/casegen/test_environment.py checks that the two agree).
"""
import os

FOAM_MPI_ENV = {
    "WM_PROJECT_DIR": "/usr/share/openfoam",
    "OMPI_ALLOW_RUN_AS_ROOT": "1",
    "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM": "1",
    "OMPI_MCA_btl_vader_single_copy_mechanism": "none",
    "OMPI_MCA_rmaps_base_oversubscribe": "1",
}


def foam_mpi_env(base=None):
    """A copy of base (default: os.environ) with every FOAM_MPI_ENV value base does not set."""
    env = dict(os.environ if base is None else base)
    for key, value in FOAM_MPI_ENV.items():
        env.setdefault(key, value)
    return env
