# The "lifted" grounder: world-aware (lifted mentions, the world's goal grammar, refusals).
strata_add_plugin(lifted
  SOURCES src/lifted_grounder.cpp src/lifted_decode.cpp src/lifted_scoring.cpp
          src/lifted_network.cpp src/lifted_structure.cpp src/mentions.cpp src/discourse.cpp
          src/reading_index.cpp src/world_context.cpp src/word_table.cpp
          src/destinations.cpp src/unknown_nouns.cpp src/room_positions.cpp
  LINK strata::grounder_nn)
target_include_directories(lifted PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)

if(NOT STRATA_WITH_TESTS)
  return()
endif()
enable_testing()
find_package(GTest REQUIRED)
include(GoogleTest)

# A test of this plugin's parts: strata_add_test with the plugin's private headers.
function(lifted_add_test target)
  strata_add_test(${target} ${ARGN})
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
endfunction()

lifted_add_test(lifted_network_test
  SOURCES test/lifted_network_test.cpp src/lifted_network.cpp
  LINK strata::grounder_nn
  LABELS nn grounding)

lifted_add_test(lifted_grounder_test
  SOURCES test/lifted_grounder_test.cpp src/lifted_grounder.cpp src/lifted_decode.cpp
          src/lifted_scoring.cpp src/lifted_network.cpp src/lifted_structure.cpp
          src/mentions.cpp src/discourse.cpp src/reading_index.cpp src/world_context.cpp src/word_table.cpp
          src/destinations.cpp src/unknown_nouns.cpp src/room_positions.cpp
  LINK strata::grounder_nn
  TIMEOUT 600
  LABELS grounding
  FIXTURES_REQUIRED lifted_trained_model)
# One test trains the model and saves it before the others start, which load it (otherwise
# two run side by side and both train: minutes each under the sanitizers).
add_test(NAME LiftedGrounder.TrainsTheModelTheOtherTestsLoad
  COMMAND lifted_grounder_test --gtest_filter=LiftedGrounder.ProbabilitiesAreRankedAndBounded)
set_tests_properties(LiftedGrounder.TrainsTheModelTheOtherTestsLoad PROPERTIES
  FIXTURES_SETUP lifted_trained_model TIMEOUT 900 LABELS grounding)
target_compile_definitions(lifted_grounder_test PRIVATE
  STRATA_LIFTED_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  STRATA_LIFTED_TEST_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}")

lifted_add_test(lifted_discourse_test
  SOURCES test/discourse_test.cpp src/discourse.cpp src/word_table.cpp
  LABELS grounding)

lifted_add_test(lifted_mentions_test
  SOURCES test/mentions_test.cpp src/mentions.cpp src/room_positions.cpp src/word_table.cpp
  LINK strata::grounder_nn
  LABELS grounding)

lifted_add_test(lifted_unknown_nouns_test
  SOURCES test/unknown_nouns_test.cpp src/unknown_nouns.cpp src/mentions.cpp src/room_positions.cpp
          src/word_table.cpp
  LINK strata::grounder_nn
  LABELS grounding)

lifted_add_test(lifted_reading_index_test
  SOURCES test/reading_index_test.cpp src/reading_index.cpp
  LABELS grounding)

lifted_add_test(lifted_word_table_test
  SOURCES test/word_table_test.cpp src/word_table.cpp
  LABELS grounding)

lifted_add_test(lifted_room_positions_test
  SOURCES test/room_positions_test.cpp src/room_positions.cpp src/mentions.cpp src/word_table.cpp
  LINK strata::grounder_nn
  LABELS grounding)
