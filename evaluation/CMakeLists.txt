# strata_evaluation: the corpus, the grounding evaluation protocols, statistics, box plots and
# evaluation charts. Builds on the SDK (grounders are reached through plugin factories).
strata_add_library(strata_evaluation EXPORT_NAME evaluation PUBLIC strata_sdk
  PRIVATE nlohmann_json::nlohmann_json Threads::Threads)
if(STRATA_WITH_OPENCV)
  target_link_libraries(strata_evaluation PRIVATE opencv_core opencv_imgproc opencv_imgcodecs)
  target_compile_definitions(strata_evaluation PRIVATE STRATA_HAVE_OPENCV=1)
endif()
target_compile_definitions(strata_evaluation PRIVATE STRATA_SOURCE_DIR_DEFINE="${PROJECT_SOURCE_DIR}")
