# The shared neural-network layers of the runtime (strata/nn): gradient checks against central
# finite differences in double precision, the optimiser, the schedules and the codecs.
strata_add_test(nn_layers_test
  SOURCES nn_gradient_test.cpp nn_training_parts_test.cpp
  LABELS nn)
strata_add_test(nn_grounders_test
  SOURCES nn_grounders_test.cpp
  PLUGINS multi_nn multi_rnn single_rnn
  LABELS nn grounding)
