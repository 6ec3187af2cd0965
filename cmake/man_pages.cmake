# Manual pages: every docs/man/<name>.md, whose first line is "# <name>(<section>)", becomes
# <build>/share/man/man<section>/<name>.<section> (roff, by pandoc with cmake/man_page.lua), so the
# Markdown stays the one source; they are installed into share/man. Without pandoc the build goes
# on and says that the manual pages were skipped (at configure and at install time).
# -DMORPHKIT_MAN_PAGES=OFF skips them on purpose. Leaves MORPHKIT_MAN_PAGES ON only when they are
# built; MORPHKIT_MAN_DIR is <build>/share/man.
option(MORPHKIT_MAN_PAGES "Generate the manual pages from docs/man/*.md (needs pandoc)" ON)
set(MORPHKIT_MAN_DIR ${PROJECT_BINARY_DIR}/share/man)
if(MORPHKIT_MAN_PAGES)
  find_program(MORPHKIT_PANDOC pandoc DOC "pandoc, to turn docs/man/*.md into manual pages")
  if(NOT MORPHKIT_PANDOC)
    message(WARNING "pandoc not found: manual pages skipped (Debian: apt install pandoc)")
    set(MORPHKIT_MAN_PAGES OFF)
  endif()
endif()
if(NOT MORPHKIT_MAN_PAGES)
  message(STATUS "Manual pages skipped")
  install(CODE "message(STATUS \"Manual pages skipped: pandoc was not found or MORPHKIT_MAN_PAGES is OFF\")")
  return()
endif()
file(GLOB morphkit_man_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/docs/man/*.md)

set(filter ${PROJECT_SOURCE_DIR}/cmake/man_page.lua)
set(pages)
foreach(md ${morphkit_man_sources})
  get_filename_component(name ${md} NAME_WE)
  file(STRINGS ${md} heading LIMIT_COUNT 1)
  if(NOT heading MATCHES "^# ${name}\\(([1-9])\\)$")
    message(FATAL_ERROR "${md}: the first line must be \"# ${name}(SECTION)\", found \"${heading}\"")
  endif()
  set(section ${CMAKE_MATCH_1})
  set(page ${MORPHKIT_MAN_DIR}/man${section}/${name}.${section})
  # The first heading becomes the title (.TH name section), the others move up one level.
  add_custom_command(OUTPUT ${page}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${MORPHKIT_MAN_DIR}/man${section}
    COMMAND ${MORPHKIT_PANDOC} --standalone --from markdown --to man
            --shift-heading-level-by=-1 --lua-filter ${filter}
            --metadata "footer=morphkit ${PROJECT_VERSION}" --metadata "header=morphkit manual"
            --output ${page}.tmp ${md}
    COMMAND ${CMAKE_COMMAND} -E rename ${page}.tmp ${page}
    DEPENDS ${md} ${filter}
    COMMENT "Manual page ${name}(${section})"
    VERBATIM)
  install(FILES ${page} DESTINATION ${CMAKE_INSTALL_MANDIR}/man${section})
  list(APPEND pages ${page})
endforeach()
add_custom_target(man ALL DEPENDS ${pages})
