# Install tests (docs/install.md): `cmake --install` into a temporary prefix, used with the build
# out of reach, and the Debian package built by CPack from the same binaries. Both run on every
# tool of tools/*/main.cpp and every page of docs/man/*.md, one at a time (both write
# <build>/install_manifest.txt, which they save and restore).
get_property(tools GLOBAL PROPERTY MORPHKIT_TOOLS)
add_test(NAME install.prefix_tools_man_pages_workflow
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/work-prefix ${MORPHKIT_MAN_PAGES} ${tools})
set_tests_properties(install.prefix_tools_man_pages_workflow
  PROPERTIES LABELS install TIMEOUT 600 RESOURCE_LOCK morphkit_install_manifest)
add_test(NAME install.deb_contents_dependencies
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/deb_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/work-deb ${MORPHKIT_MAN_PAGES} ${tools})
# Skipped (exit 77) without dpkg-deb and dpkg-shlibdeps (Debian package dpkg-dev).
set_tests_properties(install.deb_contents_dependencies
  PROPERTIES LABELS install SKIP_RETURN_CODE 77 TIMEOUT 600
             RESOURCE_LOCK morphkit_install_manifest)
