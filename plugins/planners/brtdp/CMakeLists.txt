# plugins/planners/brtdp: Bounded RTDP, flat planner and MdpSolver.
strata_add_plugin(brtdp SOURCES src/bound_table.cpp src/bounded_rtdp.cpp src/brtdp_params.cpp
                         src/brtdp_planner.cpp)
target_include_directories(brtdp PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)

if(STRATA_WITH_TESTS)
  find_package(GTest REQUIRED)  # also found by plugins/CMakeLists.txt; harmless twice
  include(GoogleTest)
  # The algorithm on small MDPs with known values; compiled in, so it needs no domain.
  strata_add_test(brtdp_algorithm_test
    SOURCES test/bound_table_test.cpp test/bounded_rtdp_test.cpp src/bound_table.cpp
            src/bounded_rtdp.cpp
    PLUGINS brtdp TIMEOUT 120 LABELS planners)
  target_include_directories(brtdp_algorithm_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
endif()
