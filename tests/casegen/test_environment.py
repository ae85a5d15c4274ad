"""One environment for OpenFOAM and MPI: erodem_gas.environment defines it, scripts/env.sh must
export exactly the same values for shells (the test sources it in an empty environment and
compares), and both keep a value the user has already set."""
import os
import subprocess
import unittest

from erodem_gas import environment

REPO = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
ENV_SH = os.path.join(REPO, "scripts", "env.sh")


def sourced(start):
    """The environment after `source scripts/env.sh` in bash started with exactly `start`."""
    r = subprocess.run(["/bin/bash", "-c", f'source "{ENV_SH}" && env -0'], env=start,
                       capture_output=True, check=True)
    return dict(item.split("=", 1) for item in r.stdout.decode().split("\0") if "=" in item)


class Environment(unittest.TestCase):
    def test_the_values_debian_needs(self):
        # DESIGN notes: Debian's OpenFOAM finds etc/controlDict through WM_PROJECT_DIR; OpenMPI
        # as root needs both ALLOW flags; these containers lack the vader single-copy mechanism.
        env = environment.FOAM_MPI_ENV
        self.assertEqual(env["WM_PROJECT_DIR"], "/usr/share/openfoam")
        self.assertTrue(os.path.isfile(os.path.join(env["WM_PROJECT_DIR"], "etc", "controlDict")))
        self.assertEqual(env["OMPI_ALLOW_RUN_AS_ROOT"], "1")
        self.assertEqual(env["OMPI_ALLOW_RUN_AS_ROOT_CONFIRM"], "1")
        self.assertEqual(env["OMPI_MCA_btl_vader_single_copy_mechanism"], "none")

    def test_env_sh_exports_the_same_values(self):
        base = {"PATH": "/usr/bin:/bin"}
        after = sourced(base)
        added = {k: v for k, v in after.items() if k not in base and k not in ("PWD", "SHLVL", "_")}
        self.assertEqual(added, environment.FOAM_MPI_ENV)

    def test_a_value_already_set_wins_in_both(self):
        mine = {k: f"mine-{k}" for k in environment.FOAM_MPI_ENV}
        base = dict(mine, PATH="/usr/bin:/bin")
        after = sourced(base)
        self.assertEqual({k: after[k] for k in mine}, mine)
        py = environment.foam_mpi_env(base)
        self.assertEqual({k: py[k] for k in mine}, mine)
        self.assertEqual(environment.foam_mpi_env({"PATH": "/bin"}),
                         dict(environment.FOAM_MPI_ENV, PATH="/bin"))


if __name__ == "__main__":
    unittest.main()
