# Global planning (planners/global) over the collision world (maps/collision): BM_PlanGlobal,
# BM_CollisionSnapshot, BM_CollisionQuery, on the mine_entrance ground-truth map and the recorded
# geb079 OctoMap (HERO_DATA_DIR at run time overrides the configured data folder).
list(APPEND HERO_BENCH_SOURCES bench_planners.cpp)
list(APPEND HERO_BENCH_LIBS hero_planners_global hero_maps_collision hero_sim_ground_truth octomap
     octomath)
set_source_files_properties(bench_planners.cpp PROPERTIES
  COMPILE_DEFINITIONS "HERO_WORLDS_DIR=\"${PROJECT_SOURCE_DIR}/missions/worlds\";HERO_BENCH_DATA_DIR=\"${HERO_DATA_DIR}\"")
