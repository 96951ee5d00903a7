# The layering check (cmake/CheckLayering.cmake) on this tree, and on a tree of deliberately bad
# includes (bad_tree/) to show it fails where it should.
add_test(NAME layering_check
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/CheckLayering.cmake)
add_test(NAME layering_check_catches_bad_includes
  COMMAND ${CMAKE_COMMAND} -DCHECK=${PROJECT_SOURCE_DIR}/cmake/CheckLayering.cmake
          -DTREE=${CMAKE_CURRENT_SOURCE_DIR}/bad_tree -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_violations.cmake)
set_tests_properties(layering_check layering_check_catches_bad_includes PROPERTIES LABELS layering TIMEOUT 60)

# No function body over 150 lines outside tests (scripts/check_function_length.py), and the
# check itself on a fixture with one body of 151 lines and one of 150.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME function_length_check
    COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/check_function_length.py ${PROJECT_SOURCE_DIR})
  add_test(NAME function_length_check_catches_long_bodies
    COMMAND Python3::Interpreter ${PROJECT_SOURCE_DIR}/scripts/check_function_length.py
            ${CMAKE_CURRENT_SOURCE_DIR}/long_function_tree)
  set_tests_properties(function_length_check_catches_long_bodies PROPERTIES
    PASS_REGULAR_EXPRESSION "src/functions.cpp:3: too_long: body of 151 lines"
    FAIL_REGULAR_EXPRESSION "just_fits")
  set_tests_properties(function_length_check function_length_check_catches_long_bodies PROPERTIES
    LABELS layering TIMEOUT 60)
endif()
