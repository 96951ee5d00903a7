# libstrata: loader, world config, domain, binder, executor, corpus, evaluation.
# Each concept is one file in src/ (and its header in include/strata/runtime/).
file(GLOB strata_runtime_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
add_library(strata SHARED ${strata_runtime_sources})
add_library(strata::strata ALIAS strata)
target_include_directories(strata PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(strata PUBLIC strata_sdk Eigen3::Eigen PRIVATE yaml-cpp nlohmann_json::nlohmann_json
  Threads::Threads ${CMAKE_DL_LIBS})
if(STRATA_WITH_OPENCV)
  target_link_libraries(strata PRIVATE opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio)
  target_compile_definitions(strata PRIVATE STRATA_HAVE_OPENCV=1)
endif()
target_compile_definitions(strata PRIVATE
  STRATA_BUILD_PLUGIN_DIR_DEFINE="${STRATA_BUILD_PLUGIN_DIR}"
  STRATA_BUILD_ROOT_DEFINE="${PROJECT_BINARY_DIR}"
  STRATA_SOURCE_DIR_DEFINE="${PROJECT_SOURCE_DIR}")
set_target_properties(strata PROPERTIES VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
  INSTALL_RPATH "$ORIGIN")
install(TARGETS strata EXPORT strataTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/strata DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# The `strata` program: one file per subcommand in cli/.
file(GLOB strata_cli_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp")
add_executable(strata_cli ${strata_cli_sources})
set_target_properties(strata_cli PROPERTIES OUTPUT_NAME strata
  RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin"
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
target_link_libraries(strata_cli PRIVATE strata yaml-cpp nlohmann_json::nlohmann_json Threads::Threads)
if(STRATA_WITH_OPENCV)
  target_link_libraries(strata_cli PRIVATE opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio)
  target_compile_definitions(strata_cli PRIVATE STRATA_HAVE_OPENCV=1)
endif()
if(STRATA_WITH_BENCHMARKS)
  find_package(benchmark REQUIRED)
  target_link_libraries(strata_cli PRIVATE benchmark::benchmark)
endif()
if(STRATA_WITH_DDS)
  # `strata send/watch/bench bridge` talk DDS directly through the bridge's client library
  # (plugins/bridges/dds); `strata serve` only loads the bridge plugin.
  target_link_libraries(strata_cli PRIVATE strata_dds_client)
  target_compile_definitions(strata_cli PRIVATE STRATA_HAVE_DDS=1)
endif()
install(TARGETS strata_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
