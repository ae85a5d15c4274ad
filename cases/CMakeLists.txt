# cases/: the Python user commands (package erodem: erodem.case, erodem.post) and their data
# (templates/, studies, workflow/, committed results). The packages stay in the source tree; each
# command in build/bin is generated from the one wrapper template python-command.in, which puts
# the two package roots (ERODEM_PYTHONPATH: cases/, flowfield_export/) on PYTHONPATH and runs
# its module with ERODEM_PYTHON. Conventions and outputs: docs/erodem_case.md, docs/post.md,
# docs/report.md.
set(ERODEM_PYTHON_COMMANDS
    "erodem-case=erodem.case"                    # new, run (the stages), link-gas
    "erodem-post=erodem.post.post"               # one run: wear vs bend angle, wall map, peaks
    "erodem-compare=erodem.post.compare"         # extrados curves of several runs (Figs. 7, 9a)
    "erodem-total-wear=erodem.post.totals"       # total wear rate against gas velocity (Fig. 9b)
    "erodem-sector-speed=erodem.post.particles"  # mean particle speed per bend sector (Fig. 11)
    "erodem-impact-spectra=erodem.post.spectra"  # impact speed/angle per extrados zone (Fig. 10)
    "erodem-tracks=erodem.post.tracks"           # particle tracks in the bend plane (Fig. 8)
    "erodem-report=erodem.post.report"           # study report: findings, zones, figures
    "erodem-penetration=erodem.post.penetration")  # validation study: m/kg vs bend angle
foreach(entry IN LISTS ERODEM_PYTHON_COMMANDS)
  string(REPLACE "=" ";" pair "${entry}")
  list(GET pair 0 TOOL)
  list(GET pair 1 MODULE)
  configure_file(python-command.in ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/${TOOL}
                 @ONLY FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ
                 GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
endforeach()
