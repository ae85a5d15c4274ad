"""erodem_gas: the gas side of erodem - from a case's values to a solved OpenFOAM case and field.h5.

Modules: bend (the pipe-bend geometry and bend.json), blockmesh (the O-grid blockMeshDict),
polymesh (reading the OpenFOAM mesh, STL walls), foam_dicts (the OpenFOAM dictionaries),
foam_run (running OpenFOAM and MPI tools), stage_mesh / stage_cfd / stage_export (the gas stages
of `erodem-case run`). Nothing here imports the case tool (package `erodem`, under cases/).
"""
