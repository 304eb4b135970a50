# The include graph of design.md: common includes no physics module, fluid and
# solid include only common (never each other). Checked on the sources.
add_test(NAME layering
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.cmake)
