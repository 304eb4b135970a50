# cmake -DROOT=<repo> -P check_layering.cmake : fails listing every forbidden include.
set(_rules
  "common|fluid/|solid/|coupling/|app/"
  "fluid|solid/|coupling/|app/"
  "solid|fluid/|coupling/|app/"
  "coupling|app/")
set(_bad "")
foreach(_rule ${_rules})
  string(REPLACE "|" ";" _parts "${_rule}")
  list(POP_FRONT _parts _dir)
  file(GLOB_RECURSE _files ${ROOT}/${_dir}/*.hpp ${ROOT}/${_dir}/*.cpp)
  foreach(_f ${_files})
    file(STRINGS ${_f} _incs REGEX "^[ \t]*#[ \t]*include[ \t]*\"")
    foreach(_inc ${_incs})
      foreach(_forbidden ${_parts})
        if(_inc MATCHES "\"${_forbidden}")
          list(APPEND _bad "${_f}: ${_inc}")
        endif()
      endforeach()
    endforeach()
  endforeach()
endforeach()
if(_bad)
  string(REPLACE ";" "\n  " _msg "${_bad}")
  message(FATAL_ERROR "forbidden includes (see design.md, 'The shape'):\n  ${_msg}")
endif()
message(STATUS "layering ok")
