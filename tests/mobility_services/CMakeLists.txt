# Tests of the mobility-service table (label: mobility_services).
hero_add_test(test_mobility_service MODULE mobility_services
  SOURCES test_mobility_service.cpp
  LIBS hero_mobility_services)

hero_add_test(test_service_requirements MODULE mobility_services
  SOURCES test_service_requirements.cpp
  LIBS hero_mobility_services)
# The outcome table in the docs is checked against the code so that it cannot drift.
target_compile_definitions(test_service_requirements PRIVATE
  HERO_MOBILITY_DOC="${PROJECT_SOURCE_DIR}/docs/mobility_services.md")

hero_add_test(test_logic_reinit_requester MODULE mobility_services
  SOURCES test_logic_reinit_requester.cpp
  LIBS hero_mobility_services)
