"""A test that needs a tool, a program or a Python module it does not find: skipped on a
developer's machine, failed in CI (environment variable CI = "true"), where a skip would let a
suite pass that checked nothing. The C++ twin is tests/support/require.h (ERODEM_REQUIRE).
The ctest registrations put tests/support on PYTHONPATH; CI reaches the tests from ctest's
own environment."""
import importlib
import os
import shutil
import unittest


class RequirementMissing(AssertionError):
    """Raised instead of a skip in CI: the test errors out (and ctest fails)."""


def in_ci():
    return os.environ.get("CI") == "true"


def require(condition, message):
    """Nothing when `condition` holds; else skip the test (or the class, from setUpClass; the
    module, at import) with `message`, or fail in CI."""
    if condition:
        return
    if in_ci():
        raise RequirementMissing(f"required in CI (CI=true): {message}")
    raise unittest.SkipTest(message)


def bin_dir():
    return os.environ.get("ERODEM_BIN", "")


def require_tools(*tools):
    """erodem's own commands (erodem, erodem-case, foam2h5, erodem-post, ...) in ERODEM_BIN, which
    the ctest registration sets to build/bin."""
    missing = [t for t in tools if not os.access(os.path.join(bin_dir(), t), os.X_OK)]
    require(not missing, f"ERODEM_BIN = {bin_dir()!r} has no {', '.join(missing)} "
                         "(ctest sets it to build/bin: run the test through ctest)")


def require_programs(*programs):
    """Programs on PATH (blockMesh: Debian's openfoam, sourced by scripts/env.sh; snakemake)."""
    missing = [p for p in programs if shutil.which(p) is None]
    require(not missing, f"not on PATH: {', '.join(missing)} (scripts/install-deps.sh installs "
                         "them; scripts/env.sh sets up OpenFOAM)")


def require_module(name, debian_package):
    """The module, imported; a missing one skips (fails in CI) naming its Debian package."""
    try:
        return importlib.import_module(name)
    except ImportError as e:
        require(False, f"Python module {name} not importable ({e}): apt-get install "
                       f"{debian_package}")
