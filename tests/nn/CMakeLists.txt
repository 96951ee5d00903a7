# The neural grounders through the real loader (their layers are tested in plugins/grounders/common).
strata_add_test(nn_grounders_test
  SOURCES nn_grounders_test.cpp
  PLUGINS multi_nn multi_rnn single_rnn
  LABELS nn grounding)
