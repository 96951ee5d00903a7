# The "foxglove" bridge plugin: a Foxglove WebSocket live view on libwebsockets, and its tests
# (Node clients from the Foxglove and MCAP projects, against `strata serve --foxglove`).
find_package(PkgConfig)
if(PkgConfig_FOUND)
  pkg_check_modules(LIBWEBSOCKETS IMPORTED_TARGET libwebsockets)
endif()
if(NOT LIBWEBSOCKETS_FOUND)
  message(STATUS "foxglove bridge: libwebsockets not found (apt install libwebsockets-dev), skipped")
  return()
endif()

add_library(strata_foxglove_server STATIC src/foxglove_server.cpp)
target_include_directories(strata_foxglove_server PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
target_link_libraries(strata_foxglove_server PUBLIC strata_sdk PkgConfig::LIBWEBSOCKETS
  Threads::Threads PRIVATE nlohmann_json::nlohmann_json)
set_target_properties(strata_foxglove_server PROPERTIES POSITION_INDEPENDENT_CODE ON)

strata_add_plugin(foxglove SOURCES src/foxglove_bridge.cpp
  LINK strata_foxglove_server nlohmann_json::nlohmann_json)

if(STRATA_WITH_TESTS)
  add_subdirectory(test)
endif()
