# The "single_rnn" grounder: the paper's Single-RNN (GRU over words -> 69 level-tagged classes).
strata_add_plugin(single_rnn
  SOURCES src/single_rnn_grounder.cpp src/single_rnn_network.cpp
  LINK strata::grounder_nn)
target_include_directories(single_rnn PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)

if(STRATA_WITH_TESTS)
  # The root finds GoogleTest after the plugins are added, so find it here too.
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  strata_add_test(single_rnn_network_test
    SOURCES test/single_rnn_network_test.cpp src/single_rnn_network.cpp
    LINK strata::grounder_nn
    LABELS nn grounding)
  target_include_directories(single_rnn_network_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
endif()
