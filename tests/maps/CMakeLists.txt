# Tests of maps/ (label: maps), one folder per sub-module.
foreach(sub occupancy collision)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
