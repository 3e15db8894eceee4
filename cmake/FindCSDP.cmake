# FindCSDP: Debian's libsdp-dev ships CSDP without a CMake or pkg-config file.
# Defines CSDP::CSDP (header csdp/declarations.h, library sdp, plus LAPACK/BLAS it calls).
find_path(CSDP_INCLUDE_DIR csdp/declarations.h)
find_library(CSDP_LIBRARY NAMES sdp)
find_package(LAPACK QUIET)
find_package(BLAS QUIET)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(CSDP REQUIRED_VARS CSDP_LIBRARY CSDP_INCLUDE_DIR LAPACK_FOUND BLAS_FOUND)
if(CSDP_FOUND AND NOT TARGET CSDP::CSDP)
  add_library(CSDP::CSDP UNKNOWN IMPORTED)
  set_target_properties(CSDP::CSDP PROPERTIES
    IMPORTED_LOCATION "${CSDP_LIBRARY}"
    # CSDP's headers expect NOSHORTS and BIT64 off on Debian's build; they use the
    # include directory csdp/ for their own includes.
    INTERFACE_INCLUDE_DIRECTORIES "${CSDP_INCLUDE_DIR};${CSDP_INCLUDE_DIR}/csdp"
    INTERFACE_LINK_LIBRARIES "${LAPACK_LIBRARIES};${BLAS_LIBRARIES};m")
endif()
mark_as_advanced(CSDP_INCLUDE_DIR CSDP_LIBRARY)
