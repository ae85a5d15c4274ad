"""erodem: the case tool (erodem.case) and the post-processing and study report (erodem.post).

The gas side (mesh, gas solve, export) is the package erodem_gas under flowfield_export/; imports
run one way, erodem -> erodem_gas.
"""
