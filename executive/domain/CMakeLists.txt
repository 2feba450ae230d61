# hero_bt_domain: what binds mission trees to HeRO: the blackboard entries the executive writes
# every tick (the quality vector and the services it allows), the service names for scripts, and
# the conditions that read them (docs/bt_domain_nodes.md).
add_library(hero_bt_domain
  hero_entries.cpp
  hero_blackboard_writer.cpp
  outside_inputs.cpp
  hero_enums.cpp
  choice_port.cpp
  service_watch.cpp
  quality_good.cpp
  service_available.cpp
  service_lost_for.cpp
  wait_for_quality.cpp
  reinit_attempts_left.cpp
  service_actions.cpp
  request_reinit.cpp
  service_conditions.cpp
  scripted_services.cpp
  domain_nodes.cpp
)
hero_target_defaults(hero_bt_domain)
target_link_libraries(hero_bt_domain
  PUBLIC hero_executive hero_bt_xml hero_mobility_services hero_estimation)
