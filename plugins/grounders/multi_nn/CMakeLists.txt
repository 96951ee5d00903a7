# The "multi_nn" grounder: the paper's Multi-NN (bag of words -> level head + per-level heads).
strata_add_plugin(multi_nn
  SOURCES src/multi_nn_grounder.cpp src/multi_nn_network.cpp)
target_include_directories(multi_nn PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
