# Tests of planners/ (label: planners), one folder per sub-module.
foreach(sub global local landing exploration services)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
