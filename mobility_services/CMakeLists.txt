# hero_mobility_services: which mobility service the quality vector allows, declared as data.
add_library(hero_mobility_services
  mobility_service.cpp
  service_requirements.cpp
  service_interfaces.cpp
)
hero_target_defaults(hero_mobility_services)
target_link_libraries(hero_mobility_services PUBLIC hero_estimation)
