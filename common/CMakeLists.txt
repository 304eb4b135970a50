file(GLOB_RECURSE _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(mpsfsi_common ${_srcs})
target_include_directories(mpsfsi_common PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_definitions(mpsfsi_common PUBLIC MPSFSI_VERSION="${PROJECT_VERSION}")
target_link_libraries(mpsfsi_common
  PUBLIC OpenMP::OpenMP_CXX Eigen3::Eigen yaml-cpp
  PRIVATE mpsfsi_warnings ${VTK_LIBRARIES})
