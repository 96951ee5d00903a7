# The runtime's statistics helpers (benchmarks' medians, percentiles, Wilcoxon test, box plots).
strata_add_test(statistics_test SOURCES statistics_test.cpp box_plot_test.cpp line_chart_test.cpp
                TIMEOUT 60
                LABELS statistics)
if(STRATA_WITH_OPENCV)
  target_link_libraries(statistics_test PRIVATE opencv_core opencv_imgcodecs)
  target_compile_definitions(statistics_test PRIVATE STRATA_HAVE_OPENCV=1)
endif()
