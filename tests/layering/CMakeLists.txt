# The layering check (cmake/CheckLayering.cmake) on this tree, and on a tree of deliberately bad
# includes (bad_tree/) to show it fails where it should.
add_test(NAME layering_check
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/CheckLayering.cmake)
add_test(NAME layering_check_catches_bad_includes
  COMMAND ${CMAKE_COMMAND} -DCHECK=${PROJECT_SOURCE_DIR}/cmake/CheckLayering.cmake
          -DTREE=${CMAKE_CURRENT_SOURCE_DIR}/bad_tree -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_violations.cmake)
set_tests_properties(layering_check layering_check_catches_bad_includes PROPERTIES LABELS layering TIMEOUT 60)
