"""What the plugin test scripts share: the MPI environment (erodem_gas.environment, the one
definition; the ctest registration puts flowfield_export/ on PYTHONPATH) and LIGGGHTS log parsing
(the rows of numbers between a thermo header 'Step ...' and 'Loop time')."""
from erodem_gas.environment import FOAM_MPI_ENV as MPI_ENV  # noqa: F401  (the scripts import it)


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
