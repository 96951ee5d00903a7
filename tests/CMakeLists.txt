# Each folder under tests/ with a CMakeLists.txt is a group of tests.
file(GLOB strata_test_dirs LIST_DIRECTORIES true "${CMAKE_CURRENT_SOURCE_DIR}/*")
foreach(test_dir ${strata_test_dirs})
  if(EXISTS "${test_dir}/CMakeLists.txt" AND NOT test_dir MATCHES "/fuzz$")
    add_subdirectory(${test_dir})
  endif()
endforeach()
