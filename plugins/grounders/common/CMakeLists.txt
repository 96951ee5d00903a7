# strata_grounder_nn: the neural-network layers shared by the neural grounders (strata/nn/):
# dense, GRU, embeddings, the optimiser, schedules and the multi-level network template. Only the
# grounder plugins that use them link it; it is not a plugin itself.
strata_add_library(strata_grounder_nn EXPORT_NAME grounder_nn PUBLIC strata_sdk Eigen3::Eigen
  PRIVATE Threads::Threads)

if(STRATA_WITH_TESTS)
  # The root finds GoogleTest after the plugins are added, so find it here too.
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # Gradient checks against central finite differences in double precision, the optimiser, the
  # schedules and the codecs.
  strata_add_test(nn_layers_test
    SOURCES test/nn_gradient_test.cpp test/nn_training_parts_test.cpp
            test/nn_small_product_test.cpp
    LINK strata_grounder_nn
    LABELS nn)
endif()

if(STRATA_WITH_TESTS)
  # Inference from the projection table and the aligned step weights against the encoder.
  strata_add_test(nn_gru_inference_test
    SOURCES test/nn_gru_inference_test.cpp
    LINK strata_grounder_nn
    LABELS nn)
endif()
