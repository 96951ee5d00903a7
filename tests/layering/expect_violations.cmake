# cmake -DCHECK=<CheckLayering.cmake> -DTREE=<bad_tree> -P expect_violations.cmake
# The layering check on a tree with deliberately bad includes: it must fail and name each one
# (file:line and why), and must not flag the good ones.
execute_process(COMMAND "${CMAKE_COMMAND}" -DSOURCE_DIR=${TREE} -P "${CHECK}"
                RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
set(output "${out}${err}")
if(result EQUAL 0)
  message(FATAL_ERROR "the layering check passed a tree with bad includes:\n${output}")
endif()
set(expected
  "domain/src/bad_domain.cpp:3: #include \"strata/runtime/session.hpp\": the domain layer includes the runtime layer above it"
  "cli/bad_cli.cpp:4: #include \"strata_fake/fake.hpp\": the cli layer includes a plugin's header (plugins/bodies/fake)"
  "plugins/planners/other/src/bad_plugin.cpp:2: #include \"strata_fake/fake.hpp\": plugins/planners/other includes another plugin's header (plugins/bodies/fake)"
  "plugins/planners/other/src/bad_plugin.cpp:3: #include \"strata/runtime/session.hpp\": a plugin includes the runtime layer (only its tests may)"
  "layering: 4 include(s) point up or into a plugin")
foreach(line ${expected})
  string(FIND "${output}" "${line}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the layering check did not report\n  ${line}\nIt said:\n${output}")
  endif()
endforeach()
foreach(good good_runtime.cpp good_plugin_test.cpp)
  string(FIND "${output}" "${good}" at)
  if(NOT at EQUAL -1)
    message(FATAL_ERROR "the layering check flagged an allowed include in ${good}:\n${output}")
  endif()
endforeach()
message(STATUS "the layering check reports every bad include and only those")
