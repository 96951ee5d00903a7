# strata_runtime: the plugin loader, world config, executor, session, command server, progress bar
# and map renderer. Above the domain and evaluation libraries; below the `strata` program (cli/).
# Each concept is one file in src/ (and its header in include/strata/runtime/).
strata_add_library(strata_runtime EXPORT_NAME runtime PUBLIC strata_sdk strata_domain strata_evaluation
  PRIVATE yaml-cpp nlohmann_json::nlohmann_json Threads::Threads ${CMAKE_DL_LIBS})
if(STRATA_WITH_OPENCV)
  target_link_libraries(strata_runtime PRIVATE opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio)
  target_compile_definitions(strata_runtime PRIVATE STRATA_HAVE_OPENCV=1)
endif()
target_compile_definitions(strata_runtime PRIVATE
  STRATA_BUILD_PLUGIN_DIR_DEFINE="${STRATA_BUILD_PLUGIN_DIR}"
  STRATA_BUILD_ROOT_DEFINE="${PROJECT_BINARY_DIR}"
  STRATA_SOURCE_DIR_DEFINE="${PROJECT_SOURCE_DIR}")
