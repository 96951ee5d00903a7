# strata_add_plugin(<target> SOURCES ... [LINK ...])
# Builds a Strata plugin: a MODULE library exporting only the Strata entry points. It links the
# SDK (strata::sdk) and only what LINK names, e.g. strata::domain for the Cleanup World or
# strata::grounder_nn for the shared neural layers.
function(strata_add_plugin target)
  cmake_parse_arguments(ARG "" "" "SOURCES;LINK" ${ARGN})
  add_library(${target} MODULE ${ARG_SOURCES})
  target_link_libraries(${target} PRIVATE strata::sdk ${ARG_LINK})
  set_target_properties(${target} PROPERTIES
    PREFIX ""
    OUTPUT_NAME "strata_plugin_${target}"
    CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON
    INSTALL_RPATH "$ORIGIN/../..")
  if(DEFINED STRATA_BUILD_PLUGIN_DIR)
    # In the Strata tree: collect plugins in one build folder and install them with the runtime.
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${STRATA_BUILD_PLUGIN_DIR}")
    install(TARGETS ${target} LIBRARY DESTINATION ${STRATA_PLUGIN_INSTALL_DIR})
  endif()
  if(TARGET strata_plugins)
    add_dependencies(strata_plugins ${target})
  endif()
  if(NOT CMAKE_CXX_FLAGS MATCHES "sanitize" AND NOT STRATA_SANITIZE)
    target_link_options(${target} PRIVATE "LINKER:--no-undefined")
  endif()
endfunction()

# strata_add_test(<target> SOURCES ... [LINK ...] [LABELS ...] [TIMEOUT s] [FIXTURES_REQUIRED name] [COST c])
# A GoogleTest program (linked with the runtime, domain and evaluation libraries) run by ctest with the build tree's plugins and the corpus (if present).
function(strata_add_test target)
  cmake_parse_arguments(ARG "" "TIMEOUT;FIXTURES_REQUIRED;COST" "SOURCES;LINK;LABELS;PLUGINS" ${ARGN})
  add_executable(${target} ${ARG_SOURCES})
  target_link_libraries(${target} PRIVATE strata::runtime strata::domain strata::evaluation GTest::gtest GTest::gtest_main Threads::Threads ${ARG_LINK})
  # Shared test helpers (strata_testing/...), for the runtime's tests and the plugins' alike.
  if(EXISTS "${PROJECT_SOURCE_DIR}/tests/support")
    target_include_directories(${target} PRIVATE "${PROJECT_SOURCE_DIR}/tests/support")
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 600)
  endif()
  # The test environment goes through `env` as the test launcher: gtest_discover_tests would
  # split a list-valued ENVIRONMENT property.
  set(launcher /usr/bin/env)
  if(STRATA_TEST_CORPUS_ENV)
    string(REPLACE ";" "" corpus_env "${STRATA_TEST_CORPUS_ENV}")
    list(APPEND launcher "${corpus_env}")
  endif()
  list(APPEND launcher "STRATA_PLUGIN_PATH=${STRATA_BUILD_PLUGIN_DIR}" "STRATA_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
       "STRATA_BINARY_DIR=${PROJECT_BINARY_DIR}" "STRATA_CLI=${CMAKE_BINARY_DIR}/bin/strata")
  set_target_properties(${target} PROPERTIES CROSSCOMPILING_EMULATOR "${launcher}")
  set(test_properties TIMEOUT ${ARG_TIMEOUT})
  if(ARG_LABELS)
    list(APPEND test_properties LABELS "${ARG_LABELS}")
  endif()
  # ctest -j starts costlier tests first; without it the minutes-long ones may start last and
  # run alone at the end (a fresh clone has no timing history).
  if(ARG_COST)
    list(APPEND test_properties COST "${ARG_COST}")
  endif()
  if(ARG_FIXTURES_REQUIRED)
    list(APPEND test_properties FIXTURES_REQUIRED "${ARG_FIXTURES_REQUIRED}")
  endif()
  gtest_discover_tests(${target} DISCOVERY_TIMEOUT 60 PROPERTIES ${test_properties})
  # Build only the plugins (and the CLI) this test uses, so one broken plugin does not stop others.
  foreach(plugin ${ARG_PLUGINS})
    add_dependencies(${target} ${plugin})
  endforeach()
endfunction()
