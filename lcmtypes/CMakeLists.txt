# hero_lcmtypes: the bus contract. C++ headers are generated from the .lcm files at build time, so
# the .lcm files stay the single source of truth and nothing generated is committed.
set(hero_lcm_files
  odometry_t.lcm
  imu_t.lcm
  quality_t.lcm
  stream_status_t.lcm
  hero_state_t.lcm
  reinit_request_t.lcm
  resiliency_event_t.lcm
  bt_event_t.lcm
  vehicle_command_t.lcm
  vehicle_status_t.lcm
  attitude_aid_t.lcm
  lidar_scan_t.lcm
  tree_reinit_t.lcm
  process_status_t.lcm
  operator_command_t.lcm
)
set(hero_lcm_generated_dir ${CMAKE_BINARY_DIR}/generated)

set(hero_lcm_sources "")
set(hero_lcm_headers "")
foreach(lcm_file ${hero_lcm_files})
  get_filename_component(type_name ${lcm_file} NAME_WE)
  list(APPEND hero_lcm_sources ${CMAKE_CURRENT_SOURCE_DIR}/${lcm_file})
  list(APPEND hero_lcm_headers ${hero_lcm_generated_dir}/hero_lcm/${type_name}.hpp)
endforeach()

add_custom_command(
  OUTPUT ${hero_lcm_headers}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${hero_lcm_generated_dir}
  COMMAND ${LCM_GEN} --cpp --cpp-std c++11 --cpp-hpath ${hero_lcm_generated_dir} ${hero_lcm_sources}
  DEPENDS ${hero_lcm_sources}
  COMMENT "Generating C++ for the hero_lcm message types"
  VERBATIM
)
add_custom_target(hero_lcmtypes_generate DEPENDS ${hero_lcm_headers})

# Interface only: the generated code is header-only. hero_target_defaults does not apply (it sets
# PRIVATE options, which an INTERFACE library cannot carry); every compiled consumer applies it.
# SYSTEM, because lcm-gen's output uses old-style casts that project warnings would turn into
# errors.
add_library(hero_lcmtypes INTERFACE)
target_include_directories(hero_lcmtypes SYSTEM INTERFACE ${hero_lcm_generated_dir})
target_link_libraries(hero_lcmtypes INTERFACE PkgConfig::LCM)
add_dependencies(hero_lcmtypes hero_lcmtypes_generate)
# LCM 1.3.1's C++ subscription templates trip GCC 12's UBSan vptr check on valid objects (a
# freshly constructed LCMMHSubscription is reported as having an invalid vptr; gdb shows a correct
# vtable and typeinfo, and AddressSanitizer alone is clean), so sanitized builds skip that one check
# in code that includes the LCM headers.
if(HERO_SANITIZE)
  target_compile_options(hero_lcmtypes INTERFACE -fno-sanitize=vptr)
endif()
