# The "single_rnn" grounder: the paper's Single-RNN (GRU over words -> 69 level-tagged classes).
strata_add_plugin(single_rnn
  SOURCES src/single_rnn_grounder.cpp src/single_rnn_network.cpp)
target_include_directories(single_rnn PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
