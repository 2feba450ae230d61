# planners/: global planning over the map (OMPL + FCL), exploration, local behaviors from the LiDAR,
# and the landing profiles (docs/planners.md). Sub-modules join the build when their CMakeLists.txt
# exists.
foreach(sub global local landing exploration services)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
