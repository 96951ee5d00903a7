# Plugin tests live in each plugin's test/ folder; the root finds GoogleTest only after this
# directory, so enable testing here too (ctest then descends into plugins/).
if(STRATA_WITH_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
# Every plugin folder (plugins/<kind>/<name>/) with a CMakeLists.txt is built.
file(GLOB strata_plugin_kinds LIST_DIRECTORIES true "${CMAKE_CURRENT_SOURCE_DIR}/*")
foreach(kind_dir ${strata_plugin_kinds})
  if(IS_DIRECTORY ${kind_dir})
    file(GLOB strata_plugin_dirs LIST_DIRECTORIES true "${kind_dir}/*")
    foreach(plugin_dir ${strata_plugin_dirs})
      if(EXISTS "${plugin_dir}/CMakeLists.txt")
        add_subdirectory(${plugin_dir})
      endif()
    endforeach()
  endif()
endforeach()
