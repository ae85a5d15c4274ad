# The environment erodem's scripts and tests need for OpenFOAM and MPI (source it). The values are
# those of flowfield_export/erodem_gas/environment.py, the one definition (the Python side uses it
# directly; tests/casegen/test_environment.py checks that this file exports the same). Each is a
# default: a value already set wins.
# Debian's OpenFOAM binaries find etc/controlDict through WM_PROJECT_DIR.
export WM_PROJECT_DIR=${WM_PROJECT_DIR:-/usr/share/openfoam}
# OpenMPI as root, without the single-copy mechanism these containers lack, N ranks on fewer cores.
export OMPI_ALLOW_RUN_AS_ROOT=${OMPI_ALLOW_RUN_AS_ROOT:-1}
export OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=${OMPI_ALLOW_RUN_AS_ROOT_CONFIRM:-1}
export OMPI_MCA_btl_vader_single_copy_mechanism=${OMPI_MCA_btl_vader_single_copy_mechanism:-none}
export OMPI_MCA_rmaps_base_oversubscribe=${OMPI_MCA_rmaps_base_oversubscribe:-1}
