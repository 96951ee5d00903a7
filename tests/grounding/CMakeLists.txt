# Grounding: tokenizer, model files, odd input for every grounder, determinism, and the
# paper's cross-validation (skipped where the paper's corpus is absent).
strata_add_test(grounding_test
  SOURCES tokenizer_test.cpp grounder_bad_input_test.cpp model_file_errors_test.cpp
          paper_cv_accuracy_test.cpp cross_level_test.cpp bench_grounding_test.cpp
          world_aware_protocols_test.cpp
  PLUGINS ibm2 lifted strata_cli
  LINK nlohmann_json::nlohmann_json
  TIMEOUT 1800
  COST 100
  LABELS grounding)
