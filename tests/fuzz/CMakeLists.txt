# libFuzzer targets for the files users hand us (world config, URDF, every grounder's model
# file) and the goal parser and tokenizer (configure with clang and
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

# Robot descriptions: the URDF reader and drive geometry with urdfdom (needs urdfdom; the
# simulator itself is not built).
find_package(urdfdom QUIET)
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(TINYXML QUIET IMPORTED_TARGET tinyxml)
endif()
if(urdfdom_FOUND AND TINYXML_FOUND)
  set(strata_turtlebot_dir "${PROJECT_SOURCE_DIR}/plugins/bodies/turtlebot")
  add_executable(fuzz_urdf fuzz_urdf.cpp ${strata_turtlebot_dir}/src/robot_description.cpp
                 ${strata_turtlebot_dir}/src/urdf_shape_checks.cpp
                 ${strata_turtlebot_dir}/src/drive_geometry.cpp)
  target_include_directories(fuzz_urdf PRIVATE ${strata_turtlebot_dir}/include)
  target_compile_options(fuzz_urdf PRIVATE ${strata_fuzz_flags})
  target_link_options(fuzz_urdf PRIVATE ${strata_fuzz_flags})
  target_link_libraries(fuzz_urdf PRIVATE strata_sdk urdfdom::urdfdom_model PkgConfig::TINYXML Eigen3::Eigen)
else()
  message(WARNING "urdfdom or tinyxml not found: fuzz_urdf skipped")
endif()

# Model files: each grounder's real class with its loader, on an instrumented copy of the
# network code (plugins/grounders/common/src/nn_*.cpp) built once.
set(strata_grounder_common_dir "${PROJECT_SOURCE_DIR}/plugins/grounders/common")
file(GLOB strata_fuzz_nn_sources "${strata_grounder_common_dir}/src/nn_*.cpp")
add_library(strata_fuzz_nn STATIC ${strata_fuzz_nn_sources})
target_include_directories(strata_fuzz_nn PUBLIC ${strata_grounder_common_dir}/include)
target_compile_options(strata_fuzz_nn PRIVATE -fsanitize=fuzzer-no-link,address,undefined
                       -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
target_link_libraries(strata_fuzz_nn PUBLIC strata_sdk Eigen3::Eigen Threads::Threads)

function(strata_add_model_fuzzer grounder header class namespace)
  set(dir "${PROJECT_SOURCE_DIR}/plugins/grounders/${grounder}")
  file(GLOB sources "${dir}/src/*.cpp")
  set(target fuzz_model_${grounder})
  add_executable(${target} fuzz_model_file.cpp ${sources})
  target_include_directories(${target} PRIVATE ${dir}/include)
  target_compile_definitions(${target} PRIVATE "STRATA_FUZZ_GROUNDER_HEADER=\"${header}\""
                             STRATA_FUZZ_GROUNDER_CLASS=${class}
                             STRATA_FUZZ_GROUNDER_NAMESPACE=${namespace} ${ARGN})
  target_compile_options(${target} PRIVATE ${strata_fuzz_flags})
  target_link_options(${target} PRIVATE ${strata_fuzz_flags})
  target_link_libraries(${target} PRIVATE strata_fuzz_nn)
endfunction()
strata_add_model_fuzzer(single_rnn strata_single_rnn/single_rnn_grounder.hpp
                        strata::single_rnn::SingleRnnGrounder strata::single_rnn)
strata_add_model_fuzzer(multi_nn strata_multi_nn/multi_nn_grounder.hpp
                        strata::multi_nn::MultiNnGrounder strata::multi_nn)
strata_add_model_fuzzer(multi_rnn strata_multi_rnn/multi_rnn_grounder.hpp
                        strata::multi_rnn::MultiRnnGrounder strata::multi_rnn)
strata_add_model_fuzzer(lifted strata_lifted/lifted_grounder.hpp strata::lifted::LiftedGrounder
                        strata::lifted)
strata_add_model_fuzzer(ibm2 strata_ibm2/ibm2_grounder.hpp strata::ibm2::Ibm2Grounder strata::ibm2
                        "STRATA_FUZZ_GROUNDER_HEADER2=\"strata_ibm2/ibm2_model_file.hpp\"")

# The lifted grounder reading any text in worlds of one and two blocks (its sources compiled in).
set(strata_lifted_dir "${PROJECT_SOURCE_DIR}/plugins/grounders/lifted")
file(GLOB strata_lifted_sources "${strata_lifted_dir}/src/*.cpp")
add_executable(fuzz_lifted_ground fuzz_lifted_ground.cpp ${strata_lifted_sources})
target_include_directories(fuzz_lifted_ground PRIVATE ${strata_lifted_dir}/include)
target_compile_options(fuzz_lifted_ground PRIVATE ${strata_fuzz_flags})
target_link_options(fuzz_lifted_ground PRIVATE ${strata_fuzz_flags})
target_link_libraries(fuzz_lifted_ground PRIVATE strata_fuzz_nn)

# Smoke runs: each from seeds it writes itself with the real train() and save() (model files)
# or from the shipped robot descriptions.
if(STRATA_WITH_TESTS)
  foreach(name single_rnn multi_nn multi_rnn lifted ibm2)
    set(work "${CMAKE_CURRENT_BINARY_DIR}/corpus_model_${name}")
    add_test(NAME fuzz_model_${name}_smoke
             COMMAND sh -c "rm -rf '${work}' && mkdir -p '${work}' && STRATA_FUZZ_SEED_DIR='${work}' exec '$<TARGET_FILE:fuzz_model_${name}>' -runs=5000 '${work}'")
    set_tests_properties(fuzz_model_${name}_smoke PROPERTIES LABELS fuzz TIMEOUT 300)
  endforeach()
  set(work "${CMAKE_CURRENT_BINARY_DIR}/corpus_lifted_ground")
  add_test(NAME fuzz_lifted_ground_smoke
           COMMAND sh -c "rm -rf '${work}' && cp -r '${CMAKE_CURRENT_SOURCE_DIR}/seeds/lifted_ground' '${work}' && exec '$<TARGET_FILE:fuzz_lifted_ground>' -runs=5000 '${work}'")
  set_tests_properties(fuzz_lifted_ground_smoke PROPERTIES LABELS fuzz TIMEOUT 300)
  if(TARGET fuzz_urdf)
    set(work "${CMAKE_CURRENT_BINARY_DIR}/corpus_urdf")
    add_test(NAME fuzz_urdf_smoke
             COMMAND sh -c "rm -rf '${work}' && mkdir -p '${work}' && cp '${PROJECT_SOURCE_DIR}'/robots/turtlebot/*.urdf '${CMAKE_CURRENT_SOURCE_DIR}'/seeds/urdf/*.urdf '${work}' && exec '$<TARGET_FILE:fuzz_urdf>' -runs=20000 '${work}'")
    set_tests_properties(fuzz_urdf_smoke PROPERTIES LABELS fuzz TIMEOUT 300)
  endif()
endif()

# DDS payloads (needs the DDS bridge configured for its generated types): Cyclone's validation
# of a received sample, then the bridge's decoding and the clients' printing.
if(TARGET strata_idl)
  find_package(CycloneDDS REQUIRED)
  set(strata_dds_dir "${PROJECT_SOURCE_DIR}/plugins/bridges/dds")
  get_target_property(strata_fuzz_idl_sources strata_idl INTERFACE_SOURCES)
  get_target_property(strata_fuzz_idl_include_dirs strata_idl INTERFACE_INCLUDE_DIRECTORIES)
  add_executable(fuzz_dds_payload fuzz_dds_payload.cpp ${strata_dds_dir}/src/messages.cpp
                 ${strata_dds_dir}/src/event_format.cpp ${strata_dds_dir}/src/accepted_ids.cpp
                 ${strata_dds_dir}/src/client_events.cpp
                 ${strata_fuzz_idl_sources})
  add_dependencies(fuzz_dds_payload strata_idl_generate)
  target_include_directories(fuzz_dds_payload PRIVATE ${strata_dds_dir}/include
                             ${strata_fuzz_idl_include_dirs})
  target_compile_options(fuzz_dds_payload PRIVATE ${strata_fuzz_flags})
  target_link_options(fuzz_dds_payload PRIVATE ${strata_fuzz_flags})
  target_link_libraries(fuzz_dds_payload PRIVATE strata_sdk CycloneDDS::ddsc
                        nlohmann_json::nlohmann_json)
  if(STRATA_WITH_TESTS)
    set(work "${CMAKE_CURRENT_BINARY_DIR}/corpus_dds_payload")
    add_test(NAME fuzz_dds_payload_smoke
             COMMAND sh -c "rm -rf '${work}' && mkdir -p '${work}' && STRATA_FUZZ_SEED_DIR='${work}' exec '$<TARGET_FILE:fuzz_dds_payload>' -runs=20000 '${work}'")
    set_tests_properties(fuzz_dds_payload_smoke PROPERTIES LABELS fuzz TIMEOUT 300)
  endif()
else()
  message(WARNING "the DDS bridge is not configured (STRATA_WITH_DDS=OFF): fuzz_dds_payload skipped")
endif()
