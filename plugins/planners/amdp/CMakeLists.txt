# plugins/planners/amdp: hierarchical (AMDP) planner over the domain's task hierarchy.
strata_add_plugin(amdp SOURCES src/amdp_params.cpp src/amdp_planner.cpp src/exact_solver.cpp)
target_include_directories(amdp PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)

if(STRATA_WITH_TESTS)
  find_package(GTest REQUIRED)  # also found by plugins/CMakeLists.txt; harmless twice
  include(GoogleTest)
  # On the shipped worlds: needs the domain (strata_domain) and both planner plugins.
  strata_add_test(planners_cleanup_test
    SOURCES test/cleanup_fixture.cpp test/cleanup_planning_test.cpp
    PLUGINS amdp brtdp TIMEOUT 900 LABELS planners)
  # Issue 11's floor: every reachable region goal from every start of the paper's map and 200
  # seeded starts of the doubled map.
  strata_add_test(planners_reachable_goals_test
    SOURCES test/cleanup_fixture.cpp test/reachable_goals_test.cpp
    PLUGINS amdp brtdp TIMEOUT 900 LABELS planners)
  # Issue 14: generated buildings of 36 and 100 rooms.
  strata_add_test(planners_building_test
    SOURCES test/cleanup_fixture.cpp test/building_planning_test.cpp
    PLUGINS amdp brtdp TIMEOUT 900 LABELS planners)
endif()
