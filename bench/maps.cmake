# The occupancy map (maps/occupancy): one simulated VLP-16 scan inserted into the map, and the
# frontier update after it, in mine_entrance.
list(APPEND HERO_BENCH_SOURCES bench_maps.cpp)
list(APPEND HERO_BENCH_LIBS hero_maps_occupancy hero_sim_sensors hero_sim_world)
set_source_files_properties(bench_maps.cpp PROPERTIES
  COMPILE_DEFINITIONS HERO_BENCH_MAPS_WORLDS_DIR="${PROJECT_SOURCE_DIR}/missions/worlds")
