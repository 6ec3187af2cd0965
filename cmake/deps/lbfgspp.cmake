# LBFGSpp (header-only, MIT; Debian: liblbfgspp-dev): L-BFGS-B for the GP hyper-parameter fit in
# core/posture/gaussian_process.cpp. Debian installs it in /usr/include, which the compiler searches
# anyway; this recipe makes the dependency explicit and fails early when it is missing.
if(TARGET LBFGSpp::LBFGSpp)
  return()
endif()
find_package(lbfgspp QUIET CONFIG)
if(TARGET lbfgspp)
  add_library(LBFGSpp::LBFGSpp ALIAS lbfgspp)
  return()
endif()
find_path(LBFGSPP_INCLUDE_DIR LBFGSB.h)
if(NOT LBFGSPP_INCLUDE_DIR)
  message(FATAL_ERROR "LBFGSpp not found (Debian: liblbfgspp-dev)")
endif()
add_library(LBFGSpp::LBFGSpp INTERFACE IMPORTED)
set_target_properties(LBFGSpp::LBFGSpp PROPERTIES INTERFACE_INCLUDE_DIRECTORIES ${LBFGSPP_INCLUDE_DIR})
