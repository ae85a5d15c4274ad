"""What the plugin test scripts share: the MPI environment of scripts/env.sh and LIGGGHTS log
parsing (the rows of numbers between a thermo header 'Step ...' and 'Loop time')."""

# scripts/env.sh: OpenMPI as root in containers without the single-copy mechanism.
MPI_ENV = {"OMPI_ALLOW_RUN_AS_ROOT": "1", "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM": "1",
           "OMPI_MCA_btl_vader_single_copy_mechanism": "none",
           "OMPI_MCA_rmaps_base_oversubscribe": "1"}


def thermo(log_path):
    """(header of the last thermo table, rows of numbers of all thermo tables) of a log."""
    header, rows, inside = [], [], False
    with open(log_path) as f:
        for line in f:
            words = line.split()
            if words[:1] == ["Step"]:
                header, inside = words, True
            elif line.startswith("Loop time"):
                inside = False
            elif inside and words:
                rows.append([float(w) for w in words])
    return header, rows
