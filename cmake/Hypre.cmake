# hypre (BoomerAMG) for the fluid's PPE solver "amg_hypre" (fluid/ppe_hypre.cpp).
# Optional: Debian's libhypre-dev ships no CMake config, so the header and the
# library are found by hand, with the MPI that hypre is built on. When either
# is missing the build goes on without the solver (ppe_solver_names() omits it).
option(MPSFSI_WITH_HYPRE "Build the hypre BoomerAMG PPE solver when hypre and MPI are found" ON)
set(MPSFSI_HYPRE_FOUND OFF)
if(MPSFSI_WITH_HYPRE AND MPSFSI_SANITIZE)
  # OpenMPI's MPI_Init leaks by LeakSanitizer's count (measured: 122 kB in
  # 3 357 allocations for MPI_Init + HYPRE_Init + finalize, on Debian 12's
  # OpenMPI 4.1.4), which would fail every amg_hypre test under
  # ASAN_OPTIONS=detect_leaks=1. The sanitizer build tests the build without
  # hypre instead.
  message(STATUS "MPSFSI_SANITIZE: PPE solver amg_hypre left out (OpenMPI leaks under LeakSanitizer)")
elseif(MPSFSI_WITH_HYPRE)
  find_path(HYPRE_INCLUDE_DIR HYPRE.h PATH_SUFFIXES hypre)
  find_library(HYPRE_LIBRARY HYPRE)
  if(HYPRE_INCLUDE_DIR AND HYPRE_LIBRARY)
    # The project enables CXX only: MPI's C API through the CXX component,
    # without the (deprecated) C++ bindings.
    set(MPI_CXX_SKIP_MPICXX ON)
    find_package(MPI COMPONENTS CXX QUIET)
    if(MPI_CXX_FOUND)
      add_library(mpsfsi::hypre INTERFACE IMPORTED)
      set_target_properties(mpsfsi::hypre PROPERTIES
        INTERFACE_INCLUDE_DIRECTORIES "${HYPRE_INCLUDE_DIR}"
        INTERFACE_LINK_LIBRARIES "${HYPRE_LIBRARY};MPI::MPI_CXX")
      set(MPSFSI_HYPRE_FOUND ON)
      message(STATUS "hypre: ${HYPRE_LIBRARY} (PPE solver amg_hypre enabled)")
    else()
      message(STATUS "hypre found but no MPI: PPE solver amg_hypre disabled")
    endif()
  else()
    message(STATUS "hypre not found (Debian: libhypre-dev): PPE solver amg_hypre disabled")
  endif()
endif()

# mpsfsi_link_hypre(TARGET): links hypre privately into TARGET and defines
# MPSFSI_HAVE_HYPRE there, when hypre was found.
function(mpsfsi_link_hypre target)
  if(MPSFSI_HYPRE_FOUND AND TARGET ${target})
    target_link_libraries(${target} PRIVATE mpsfsi::hypre)
    target_compile_definitions(${target} PRIVATE MPSFSI_HAVE_HYPRE)
  endif()
endfunction()
