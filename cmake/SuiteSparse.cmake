# SuiteSparse (Debian's libsuitesparse-dev ships no CMake config): find the
# libraries we use and expose them as one imported target.
find_path(SUITESPARSE_INCLUDE_DIR umfpack.h PATH_SUFFIXES suitesparse REQUIRED)
set(_ss_libs)
foreach(_lib umfpack cholmod klu amd colamd camd ccolamd btf suitesparseconfig)
  find_library(SUITESPARSE_${_lib}_LIBRARY ${_lib} REQUIRED)
  list(APPEND _ss_libs ${SUITESPARSE_${_lib}_LIBRARY})
endforeach()
add_library(SuiteSparse::SuiteSparse INTERFACE IMPORTED)
set_target_properties(SuiteSparse::SuiteSparse PROPERTIES
  INTERFACE_INCLUDE_DIRECTORIES "${SUITESPARSE_INCLUDE_DIR}"
  INTERFACE_LINK_LIBRARIES "${_ss_libs}")
