# libFuzzer targets for the world config and goal parsers (configure with clang and
# -DSTRATA_FUZZ=ON). Each target compiles its own instrumented copy of the parsing sources and
# links only the SDK, so a fuzz build does not need the rest of the runtime.
#   cmake -S . -B build-fuzz -G Ninja -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
#         -DSTRATA_FUZZ=ON -DSTRATA_WITH_TESTS=OFF -DSTRATA_WITH_BENCHMARKS=OFF
#   ninja -C build-fuzz fuzz_world_config fuzz_goal_parser
#   build-fuzz/tests/fuzz/fuzz_world_config -max_total_time=60 <copy of tests/fuzz/seeds/world_config>
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "STRATA_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++); fuzz targets skipped")
  return()
endif()

set(strata_fuzz_flags -fsanitize=fuzzer,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
set(strata_runtime_src "${PROJECT_SOURCE_DIR}/runtime/src")
set(strata_domain_src "${PROJECT_SOURCE_DIR}/domain/src")
set(strata_cleanup_sources
  ${strata_domain_src}/cleanup_geometry.cpp
  ${strata_domain_src}/cleanup_goal.cpp
  ${strata_domain_src}/cleanup_hierarchy.cpp
  ${strata_domain_src}/cleanup_level_mdps.cpp
  ${strata_domain_src}/cleanup_map_check.cpp
  ${strata_domain_src}/cleanup_state.cpp
  ${strata_domain_src}/binder.cpp
  ${PROJECT_SOURCE_DIR}/interfaces/src/goal.cpp)

function(strata_add_fuzzer target)
  add_executable(${target} ${ARGN} ${strata_cleanup_sources})
  target_include_directories(${target} PRIVATE ${strata_domain_src} ${PROJECT_SOURCE_DIR}/domain/include
                             ${PROJECT_SOURCE_DIR}/runtime/include)
  target_compile_options(${target} PRIVATE ${strata_fuzz_flags})
  target_link_options(${target} PRIVATE ${strata_fuzz_flags})
  target_link_libraries(${target} PRIVATE strata_sdk yaml-cpp ${CMAKE_DL_LIBS})
endfunction()

strata_add_fuzzer(fuzz_world_config fuzz_world_config.cpp ${strata_runtime_src}/world_config.cpp
                  ${strata_runtime_src}/plugin_loader.cpp)
strata_add_fuzzer(fuzz_goal_parser fuzz_goal_parser.cpp)

# Smoke runs over a copy of the seeds (libFuzzer adds files to its corpus folder).
if(STRATA_WITH_TESTS)
  foreach(name world_config goal_parser)
    set(work "${CMAKE_CURRENT_BINARY_DIR}/corpus_${name}")
    add_test(NAME fuzz_${name}_smoke
             COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1
                     sh -c "rm -rf '${work}' && cp -r '${CMAKE_CURRENT_SOURCE_DIR}/seeds/${name}' '${work}' && exec '$<TARGET_FILE:fuzz_${name}>' -runs=20000 '${work}'")
    set_tests_properties(fuzz_${name}_smoke PROPERTIES LABELS fuzz TIMEOUT 300)
  endforeach()
endif()

# Tokeniser + IBM2 grounding of arbitrary bytes (ibm2 plugin sources compiled in).
set(strata_ibm2_dir "${PROJECT_SOURCE_DIR}/plugins/grounders/ibm2")
add_executable(fuzz_tokenize_ground fuzz_tokenize_ground.cpp ${PROJECT_SOURCE_DIR}/interfaces/src/text.cpp
               ${strata_ibm2_dir}/src/ibm2_model.cpp ${strata_ibm2_dir}/src/ibm2_scoring.cpp
               ${strata_ibm2_dir}/src/ibm2_training.cpp)
target_include_directories(fuzz_tokenize_ground PRIVATE ${strata_ibm2_dir}/include)
target_compile_options(fuzz_tokenize_ground PRIVATE ${strata_fuzz_flags})
target_link_options(fuzz_tokenize_ground PRIVATE ${strata_fuzz_flags})
target_link_libraries(fuzz_tokenize_ground PRIVATE strata_sdk)
if(STRATA_WITH_TESTS)
  set(work "${CMAKE_CURRENT_BINARY_DIR}/corpus_tokenize_ground")
  add_test(NAME fuzz_tokenize_ground_smoke
           COMMAND sh -c "rm -rf '${work}' && cp -r '${CMAKE_CURRENT_SOURCE_DIR}/seeds/tokenize_ground' '${work}' && exec '$<TARGET_FILE:fuzz_tokenize_ground>' -runs=20000 '${work}'")
  set_tests_properties(fuzz_tokenize_ground_smoke PROPERTIES LABELS fuzz TIMEOUT 300)
endif()
