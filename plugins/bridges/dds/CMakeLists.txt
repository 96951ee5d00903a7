# The "dds" bridge plugin, its client library (used by `strata send/watch/bench bridge`) and tests.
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
  src/client_flags.cpp
  src/event_format.cpp
  src/cyclone_config.cpp
  src/messages.cpp
  src/participant.cpp
  ${strata_idl_sources})
add_dependencies(strata_dds_client strata_idl_generate)
target_include_directories(strata_dds_client PUBLIC
  "${CMAKE_CURRENT_SOURCE_DIR}/include" ${strata_idl_include_dirs})
target_link_libraries(strata_dds_client PUBLIC strata_sdk CycloneDDS::ddsc Threads::Threads
  PRIVATE nlohmann_json::nlohmann_json)
set_target_properties(strata_dds_client PROPERTIES POSITION_INDEPENDENT_CODE ON)

strata_add_plugin(dds SOURCES src/dds_bridge.cpp LINK strata_dds_client)

if(STRATA_WITH_TESTS)
  add_subdirectory(test)
endif()
