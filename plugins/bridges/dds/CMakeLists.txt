# The "dds" bridge plugin, its client library, its client programs (`strata send/watch/bench
# bridge`) and tests.
if(NOT STRATA_WITH_DDS)
  return()
endif()

find_package(CycloneDDS REQUIRED)
add_subdirectory("${PROJECT_SOURCE_DIR}/interfaces/idl" "${CMAKE_CURRENT_BINARY_DIR}/idl")

# The generated types and everything both ends of the bridge share, compiled once.
get_target_property(strata_idl_sources strata_idl INTERFACE_SOURCES)
get_target_property(strata_idl_include_dirs strata_idl INTERFACE_INCLUDE_DIRECTORIES)
add_library(strata_dds_client STATIC
  src/accepted_ids.cpp
  src/bridge_client.cpp
  src/bridge_params.cpp
  src/client_events.cpp
  src/client_flags.cpp
  src/event_format.cpp
  src/cyclone_config.cpp
  src/messages.cpp
  src/participant.cpp
  src/robot_discovery.cpp
  ${strata_idl_sources})
add_dependencies(strata_dds_client strata_idl_generate)
target_include_directories(strata_dds_client PUBLIC
  "${CMAKE_CURRENT_SOURCE_DIR}/include" ${strata_idl_include_dirs})
target_link_libraries(strata_dds_client PUBLIC strata_sdk CycloneDDS::ddsc Threads::Threads
  PRIVATE nlohmann_json::nlohmann_json)
set_target_properties(strata_dds_client PROPERTIES POSITION_INDEPENDENT_CODE ON)

strata_add_plugin(dds SOURCES src/dds_bridge.cpp LINK strata_dds_client)

# The clients as external commands: `strata NAME` runs the program strata-NAME found beside it,
# so they are built into the folder of `strata` and installed beside it.
add_custom_target(strata_dds_commands)
foreach(command send watch bench_bridge)
  string(REPLACE "_" "-" program "strata-${command}")
  add_executable(strata_dds_${command} cli/command_${command}.cpp cli/external_main.cpp)
  set_target_properties(strata_dds_${command} PROPERTIES OUTPUT_NAME ${program}
    RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin"
    INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
  target_link_libraries(strata_dds_${command} PRIVATE strata_dds_client strata::sdk
    nlohmann_json::nlohmann_json Threads::Threads)
  target_compile_definitions(strata_dds_${command} PRIVATE STRATA_HAVE_DDS=1)
  install(TARGETS strata_dds_${command} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  add_dependencies(strata_dds_commands strata_dds_${command})
endforeach()
target_link_libraries(strata_dds_bench_bridge PRIVATE strata::evaluation)  # percentile

if(STRATA_WITH_TESTS)
  add_subdirectory(test)
endif()
