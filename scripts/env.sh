# Environment every erodem script and test needs (source it). See ../DESIGN notes in README.
# Debian's OpenFOAM binaries find etc/controlDict through WM_PROJECT_DIR.
export WM_PROJECT_DIR=${WM_PROJECT_DIR:-/usr/share/openfoam}
# OpenMPI as root, and the single-copy mechanism that these containers lack.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
export OMPI_MCA_btl_vader_single_copy_mechanism=none
export OMPI_MCA_rmaps_base_oversubscribe=${OMPI_MCA_rmaps_base_oversubscribe:-1}
