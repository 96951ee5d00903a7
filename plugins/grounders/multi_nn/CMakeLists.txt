# The "multi_nn" grounder: the paper's Multi-NN (bag of words -> level head + per-level heads).
strata_add_plugin(multi_nn
  SOURCES src/multi_nn_grounder.cpp src/multi_nn_network.cpp
  LINK strata::grounder_nn)
target_include_directories(multi_nn PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)

if(STRATA_WITH_TESTS)
  # The root finds GoogleTest after the plugins are added, so find it here too.
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  strata_add_test(multi_nn_network_test
    SOURCES test/multi_nn_network_test.cpp src/multi_nn_network.cpp
    LINK strata::grounder_nn
    LABELS nn grounding)
  target_include_directories(multi_nn_network_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
endif()
