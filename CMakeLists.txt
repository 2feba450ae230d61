cmake_minimum_required(VERSION 3.25)
# C is enabled because PCL's CMake configuration pulls VTK, which needs it.
project(HeRO VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(HERO_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HERO_BUILD_TESTS "Build the GoogleTest suites" ON)
option(HERO_BUILD_BENCH "Build the Google Benchmark programs" ON)
set(HERO_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH
    "Recorded data for tests (overridden at run time by the HERO_DATA_DIR environment variable)")

if(HERO_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

include(cmake/HeroTargets.cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LCM REQUIRED IMPORTED_TARGET lcm)
find_program(LCM_GEN lcm-gen REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# Found once here so every module sees the same imported targets; only the few translation units
# that need them include their headers.
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(PCL REQUIRED COMPONENTS common io filters)
find_package(octomap REQUIRED)
find_package(fcl REQUIRED)
find_package(ompl REQUIRED)

# Modules in dependency order; a module folder joins the build when its first code arrives.
foreach(module lcmtypes estimation mobility_services controllers maps planners executive runtime sim apps)
  if(EXISTS ${CMAKE_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()

# Heap-allocation counting for the no-allocation tests and hero_bench (an object library, so its
# operator new replacement is always linked into the programs that use it).
if(HERO_BUILD_TESTS OR HERO_BUILD_BENCH)
  add_library(hero_alloc_counter OBJECT tests/support/allocation_counter.cpp)
  hero_target_defaults(hero_alloc_counter)
endif()

if(HERO_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
  add_subdirectory(fuzz)
endif()
if(HERO_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  if(EXISTS ${CMAKE_SOURCE_DIR}/bench/CMakeLists.txt)
    add_subdirectory(bench)
  endif()
endif()
