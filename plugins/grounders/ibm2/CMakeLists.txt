# The "ibm2" grounder: IBM Model 2 trained as in Arumugam et al. (RSS 2017), reranking the
# level-tagged candidate goals.
strata_add_plugin(ibm2
  SOURCES src/ibm2_grounder.cpp src/ibm2_params.cpp src/ibm2_model.cpp src/ibm2_model_file.cpp src/ibm2_scoring.cpp
          src/ibm2_training.cpp)
target_include_directories(ibm2 PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)

if(STRATA_WITH_TESTS)
  # The root finds GoogleTest after the plugins are added, so find it here too.
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # The model code is tested directly (linked from its sources) and through the plugin.
  strata_add_test(ibm2_test
    SOURCES test/ibm2_training_test.cpp test/ibm2_grounder_test.cpp
            src/ibm2_model.cpp src/ibm2_model_file.cpp src/ibm2_scoring.cpp src/ibm2_training.cpp
    PLUGINS ibm2
    LABELS grounding)
  target_include_directories(ibm2_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
endif()
