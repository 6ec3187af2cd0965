# The Debian package: `cpack -G DEB` in the build folder (or scripts/package.sh) packs what
# `cmake --install` installs, under /usr. Its Depends are computed by dpkg-shlibdeps from the
# shared libraries the tools link, so they follow whatever image or maths libraries the tools use.
if(NOT MORPHKIT_TOP_LEVEL)
  return()
endif()
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME morphkit)
set(CPACK_PACKAGE_VENDOR morphkit)
set(CPACK_PACKAGE_CONTACT "morphkit maintainers <maintainers@users.noreply.morphkit.example>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
    "planar shape morphing and Kinect posture correction tools")
# The long description, after the summary line: lines of at most 80 characters for dpkg.
string(JOIN "\n" CPACK_DEBIAN_PACKAGE_DESCRIPTION
  "Compatible triangulation of two shapes (polygons or silhouette images),"
  "compatible refinement, as-rigid-as-possible interpolation (JSON, OBJ and"
  "glTF frames), textured rendering (PNG sequences, contact sheets, GIF) and"
  "Kinect posture correction with local mixtures of Gaussian processes; one"
  "small tool per step, with manual pages and a Snakemake batch workflow.")
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)  # morphkit_<version>-<release>_<arch>.deb
set(CPACK_DEBIAN_PACKAGE_RELEASE 1)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# The batch workflow (share/morphkit) needs Snakemake; the tools do not.
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS snakemake)
set(CPACK_DEBIAN_PACKAGE_SUGGESTS man-db)
include(CPack)
