# Every plugin folder (plugins/<kind>/<name>/) with a CMakeLists.txt is built, and so is a
# kind's shared library folder (e.g. plugins/grounders/common, the neural layers).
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
