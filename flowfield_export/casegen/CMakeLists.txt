# flowfield_export/casegen: erodem-case, the pipe-bend case tool (Python, stdlib + numpy).
# The package stays in the source tree; build/bin/erodem-case is a wrapper that runs it with the
# system interpreter and points it at the bin directory that holds foam2h5.
configure_file(erodem-case.in ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/erodem-case
               @ONLY FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ
               GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
