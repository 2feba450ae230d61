# Test support: where recorded data lives, and skip-or-fail when it is absent.
add_library(hero_test_support support/data_dir.cpp)
hero_target_defaults(hero_test_support)
target_link_libraries(hero_test_support PUBLIC GTest::gtest)
target_compile_definitions(hero_test_support PRIVATE HERO_DEFAULT_DATA_DIR="${HERO_DATA_DIR}")

foreach(module lcmtypes estimation mobility_services executive controllers maps planners runtime sim apps trees)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
