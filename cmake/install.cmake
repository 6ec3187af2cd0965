# What `cmake --install <build> [--prefix P]` puts where, besides the tools in P/bin
# (tools/CMakeLists.txt); docs/install.md describes the layout. Everything is found relative to
# P, so an installed tree can be moved.
#   P/share/man/man1/<tool>.1          cmake/man_pages.cmake, from docs/man/<tool>.md
#   P/share/doc/morphkit/              the README, the licence and the user documentation
#   P/share/morphkit/workflow/         the Snakemake workflow (Snakefile, config, scripts, profiles)
#   P/share/morphkit/scripts/batch.sh  the batch driver; it finds the tools in P/bin
include(${CMAKE_CURRENT_LIST_DIR}/man_pages.cmake)

install(FILES README.md LICENSE docs/formats.md docs/batch.md docs/install.md
        DESTINATION ${CMAKE_INSTALL_DOCDIR})

set(MORPHKIT_DATA_DIR ${CMAKE_INSTALL_DATADIR}/morphkit)
install(DIRECTORY workflow/ DESTINATION ${MORPHKIT_DATA_DIR}/workflow
        PATTERN ".snakemake" EXCLUDE
        PATTERN "__pycache__" EXCLUDE
        PATTERN "*.sh" PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE
                                   WORLD_READ WORLD_EXECUTE)
install(PROGRAMS scripts/batch.sh DESTINATION ${MORPHKIT_DATA_DIR}/scripts)
