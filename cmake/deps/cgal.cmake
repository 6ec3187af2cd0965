# CGAL is GPL-3.0-or-later; it is used only inside core/triangulation/cdt_cgal.cpp.
if(TARGET CGAL::CGAL)
  return()
endif()
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(CGAL REQUIRED)
