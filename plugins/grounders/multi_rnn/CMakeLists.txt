# The "multi_rnn" grounder: the paper's Multi-RNN (GRU encoder -> level head + per-level heads).
strata_add_plugin(multi_rnn
  SOURCES src/multi_rnn_grounder.cpp src/multi_rnn_network.cpp)
target_include_directories(multi_rnn PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
