# plugins/planners/amdp: hierarchical (AMDP) planner over the domain's task hierarchy.
strata_add_plugin(amdp SOURCES src/amdp_planner.cpp)
target_include_directories(amdp PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)

if(STRATA_WITH_TESTS)
  find_package(GTest REQUIRED)  # also found by plugins/CMakeLists.txt; harmless twice
  include(GoogleTest)
  # On the shipped worlds: needs the domain (strata_domain) and both planner plugins.
  strata_add_test(planners_cleanup_test
    SOURCES test/cleanup_fixture.cpp test/cleanup_planning_test.cpp
    PLUGINS amdp brtdp TIMEOUT 900 LABELS planners)
endif()
