# Tests of the HeRO domain nodes and the blackboard writer (label: executive).
hero_add_test(test_bt_domain MODULE executive
  SOURCES test_hero_entries.cpp test_domain_conditions.cpp test_service_fallback.cpp
          test_service_nodes.cpp
  LIBS hero_bt_domain hero_bt_testing)
# Its own executable: it replaces the global operator new to count allocations.
hero_add_test(test_bt_domain_alloc MODULE executive
  SOURCES test_domain_alloc.cpp
  LIBS hero_bt_domain hero_alloc_counter)
