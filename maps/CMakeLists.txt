# maps/: the occupancy map built from LiDAR scans, its frontiers, and the collision world the
# planners check against (docs/maps.md). Sub-modules join the build when their CMakeLists.txt exists.
foreach(sub occupancy collision)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${sub}/CMakeLists.txt)
    add_subdirectory(${sub})
  endif()
endforeach()
