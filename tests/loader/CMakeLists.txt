# Plugin loader tests, with deliberately broken plugins built into their own folder (not the
# runtime's plugin folder, so they never disturb other tests).
set(broken_dir "${CMAKE_CURRENT_BINARY_DIR}/broken_plugins")
foreach(name wrong_abi no_entry throwing_factory failing_configure undefined_symbol)
  add_library(broken_${name} MODULE broken/${name}_plugin.cpp)
  target_link_libraries(broken_${name} PRIVATE strata_sdk)
  set_target_properties(broken_${name} PROPERTIES PREFIX "" OUTPUT_NAME "strata_plugin_${name}"
    LIBRARY_OUTPUT_DIRECTORY "${broken_dir}")
  list(APPEND broken_targets broken_${name})
endforeach()

strata_add_test(loader_test SOURCES plugin_loader_test.cpp parameters_test.cpp model_file_test.cpp input_file_test.cpp
                sdk_values_test.cpp)
add_dependencies(loader_test ${broken_targets})
target_compile_definitions(loader_test PRIVATE STRATA_BROKEN_PLUGIN_DIR="${broken_dir}")
