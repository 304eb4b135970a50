# One GoogleTest binary per module: tests/<module>/*_test.cpp.
find_package(GTest REQUIRED)
include(GoogleTest)

set(MPSFSI_SHARED_DIR "${PROJECT_SOURCE_DIR}/../shared" CACHE PATH
    "The project's shared/ folder (paper, refdata) beside the checkout")

foreach(_mod common fluid solid coupling app)
  file(GLOB _tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${_mod}/*_test.cpp)
  if(_tests AND TARGET mpsfsi_${_mod})
    add_executable(test_${_mod} ${_tests})
    target_link_libraries(test_${_mod} PRIVATE mpsfsi_${_mod} GTest::gtest GTest::gtest_main mpsfsi_warnings
                                               ${VTK_LIBRARIES})
    target_compile_definitions(test_${_mod} PRIVATE
      MPSFSI_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
      MPSFSI_REFDATA_DIR="${MPSFSI_SHARED_DIR}/refdata"
      MPSFSI_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
      $<$<TARGET_EXISTS:mpsfsi>:MPSFSI_BINARY="$<TARGET_FILE:mpsfsi>">)
    gtest_discover_tests(test_${_mod} DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 600)
  endif()
endforeach()

# Extra test scripts (layering, CLI end to end) register themselves here.
file(GLOB _extra CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(_f ${_extra})
  include(${_f})
endforeach()
