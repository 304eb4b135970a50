cmake_minimum_required(VERSION 3.20)
project(mpsfsi VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MPSFSI_BUILD_TESTS "Build the unit and regression tests" ON)
option(MPSFSI_BUILD_BENCH "Build the benchmarks in bench/" ON)
option(MPSFSI_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MPSFSI_NATIVE "Compile for this machine's CPU (-march=native); OFF for binaries that run on any x86-64" ON)

find_package(OpenMP REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel CommonMisc IOXML)
include(cmake/SuiteSparse.cmake)
include(cmake/Hypre.cmake)  # optional: PPE solver amg_hypre

# Warnings for our own targets only (third-party headers are SYSTEM includes).
add_library(mpsfsi_warnings INTERFACE)
target_compile_options(mpsfsi_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 reports -Wrestrict falsely inside std::string concatenation at -O3
  # (GCC bug 105329); the warning points into libstdc++, not at our code.
  target_compile_options(mpsfsi_warnings INTERFACE -Wno-restrict)
endif()
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  # std::sqrt need not set errno for a negative argument (no code reads errno
  # after math functions; strtod's ERANGE is unaffected). With errno, GCC
  # keeps every sqrt scalar behind a sign test: the neighbour search's sqrt
  # pass was 39 % of its time (session 7). Results are the same to the bit
  # (sqrt is correctly rounded either way).
  add_compile_options(-fno-math-errno)  # every target
endif()
if(MPSFSI_NATIVE)
  # The setup builds on the machine that runs the code (CI included), so the
  # compiler may use all its instructions (AVX2/AVX-512, FMA): the 24 444-
  # particle dam break runs about 5 % faster (docs/fluid-speed.md, "Session 6").
  # Results differ from a generic build in the last bits (fused multiply-add)
  # but stay the same on any number of threads.
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-march=native MPSFSI_HAVE_MARCH_NATIVE)
  if(MPSFSI_HAVE_MARCH_NATIVE)
    add_compile_options(-march=native)  # every target: libraries, app, tests, benchmarks
  else()
    message(STATUS "mpsfsi: the compiler does not take -march=native; building for the generic CPU")
  endif()
endif()
if(MPSFSI_SANITIZE)
  target_compile_options(mpsfsi_warnings INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
  # In the optimised build with debug info (the asan preset, scripts/setup.sh asan): -O1 and
  # line tables only (-g1), which is what the sanitizers' reports need. At -O2 -g the
  # sanitizer build took 18 of CI's 25 minutes; app/cli.cpp alone compiled in 75 s, at
  # -O1 -g1 in 38 s.
  target_compile_options(mpsfsi_warnings INTERFACE "$<$<CONFIG:RelWithDebInfo>:-O1;-g1>")
  target_link_options(mpsfsi_warnings INTERFACE -fsanitize=address,undefined)
endif()

# One library target per module folder; a folder without sources gets no target.
# The link graph is the include graph: fluid and solid link common only.
include(cmake/Module.cmake)
add_subdirectory(common)
mpsfsi_optional_module(fluid mpsfsi_common)
mpsfsi_link_hypre(mpsfsi_fluid)
mpsfsi_optional_module(solid mpsfsi_common)
if(TARGET mpsfsi_solid)
  # LAPACK's dgbtrf: the dense band LU of solid/band_lu.cpp (OpenBLAS's under Debian's
  # alternatives when libopenblas0-pthread is installed).
  find_package(LAPACK REQUIRED)
  target_link_libraries(mpsfsi_solid PRIVATE LAPACK::LAPACK)
endif()
set(_coupling_deps mpsfsi_common)
foreach(_m fluid solid)
  if(TARGET mpsfsi_${_m})
    list(APPEND _coupling_deps mpsfsi_${_m})
  endif()
endforeach()
mpsfsi_optional_module(coupling ${_coupling_deps})
add_subdirectory(app)

if(MPSFSI_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MPSFSI_BUILD_BENCH)
  find_package(benchmark QUIET)
  add_subdirectory(bench)
endif()
