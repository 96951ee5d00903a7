# The `strata` program: one file per subcommand, on top of the runtime, domain and evaluation.
file(GLOB strata_cli_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
add_executable(strata_cli ${strata_cli_sources})
set_target_properties(strata_cli PROPERTIES OUTPUT_NAME strata
  RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/bin"
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
target_link_libraries(strata_cli PRIVATE strata_runtime strata_domain strata_evaluation yaml-cpp
  nlohmann_json::nlohmann_json Threads::Threads)
if(STRATA_WITH_OPENCV)
  target_link_libraries(strata_cli PRIVATE opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio)
  target_compile_definitions(strata_cli PRIVATE STRATA_HAVE_OPENCV=1)
endif()
if(STRATA_WITH_BENCHMARKS)
  find_package(benchmark REQUIRED)
  target_link_libraries(strata_cli PRIVATE benchmark::benchmark)
endif()
install(TARGETS strata_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
