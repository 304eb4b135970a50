# mpsfsi_optional_module(NAME DEPS...): library mpsfsi_NAME from NAME/*.cpp,
# created only when the folder has sources.
function(mpsfsi_optional_module name)
  file(GLOB _srcs CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/${name}/*.cpp)
  if(NOT _srcs)
    return()
  endif()
  add_library(mpsfsi_${name} ${_srcs})
  target_include_directories(mpsfsi_${name} PUBLIC ${PROJECT_SOURCE_DIR})
  # The physics modules solve sparse systems with SuiteSparse (UMFPACK, CHOLMOD).
  target_link_libraries(mpsfsi_${name} PUBLIC ${ARGN} SuiteSparse::SuiteSparse PRIVATE mpsfsi_warnings)
  if(EXISTS ${PROJECT_SOURCE_DIR}/${name}/CMakeLists.txt)
    add_subdirectory(${PROJECT_SOURCE_DIR}/${name} ${PROJECT_BINARY_DIR}/${name})
  endif()
endfunction()
