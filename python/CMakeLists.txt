# The `strata` Python module (pybind11) over the runtime library: a layer above the runtime,
# like cli/. Built into build/python/ (import it with PYTHONPATH=build/python, no install) and
# installed into the interpreter's site-packages layout under the install prefix.
pybind11_add_module(strata_python MODULE
  src/module.cpp src/exceptions.cpp src/world_bindings.cpp src/eval_bindings.cpp
  src/conversions.cpp)
target_link_libraries(strata_python PRIVATE strata_runtime strata_domain strata_evaluation
  nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})
set(STRATA_PYTHON_BUILD_DIR "${CMAKE_BINARY_DIR}/python")

# <prefix>/lib/python3.X/dist-packages on Debian (on its sys.path for /usr/local), else the
# interpreter's own site-packages layout.
if(NOT DEFINED STRATA_PYTHON_INSTALL_DIR)
  execute_process(COMMAND "${Python_EXECUTABLE}" -c [[
import os, sysconfig
path = os.path.relpath(sysconfig.get_path("platlib", "posix_prefix", vars={"platbase": "/P", "base": "/P"}), "/P")
print(path.replace("site-packages", "dist-packages") if "deb_system" in sysconfig.get_scheme_names() else path, end="")
]] OUTPUT_VARIABLE strata_python_site RESULT_VARIABLE strata_python_site_result)
  if(NOT strata_python_site_result EQUAL 0)
    message(FATAL_ERROR "cannot ask ${Python_EXECUTABLE} for its site-packages layout")
  endif()
  set(STRATA_PYTHON_INSTALL_DIR "${strata_python_site}" CACHE STRING
      "Where `cmake --install` puts the strata module, relative to the prefix")
endif()
file(RELATIVE_PATH strata_python_to_plugins "/P/${STRATA_PYTHON_INSTALL_DIR}" "/P/${STRATA_PLUGIN_INSTALL_DIR}")
file(RELATIVE_PATH strata_python_to_libs "/P/${STRATA_PYTHON_INSTALL_DIR}" "/P/${CMAKE_INSTALL_LIBDIR}")
target_compile_definitions(strata_python PRIVATE
  STRATA_PYTHON_INSTALLED_PLUGIN_DIR="${strata_python_to_plugins}"
  STRATA_PYTHON_BUILD_PLUGIN_DIR="${STRATA_BUILD_PLUGIN_DIR}")
set_target_properties(strata_python PROPERTIES
  OUTPUT_NAME strata
  LIBRARY_OUTPUT_DIRECTORY "${STRATA_PYTHON_BUILD_DIR}"
  INSTALL_RPATH "$ORIGIN/${strata_python_to_libs}")
# The type stub beside the module, for editors (in the build tree too).
configure_file(strata.pyi "${STRATA_PYTHON_BUILD_DIR}/strata.pyi" COPYONLY)
install(TARGETS strata_python LIBRARY DESTINATION "${STRATA_PYTHON_INSTALL_DIR}")
install(FILES strata.pyi DESTINATION "${STRATA_PYTHON_INSTALL_DIR}")

if(STRATA_WITH_TESTS)
  # pytest from ctest: the module from the build tree, the build's plugins and CLI, the corpus.
  # In a sanitizer build python3 itself is not instrumented, so the ASan runtime is preloaded,
  # with libstdc++ (python3 does not link it, and ASan must find the real __cxa_throw when it
  # starts), and leaks are not reported (the interpreter keeps its objects on purpose).
  set(strata_python_test_env
    "PYTHONPATH=${STRATA_PYTHON_BUILD_DIR}"
    "STRATA_PLUGIN_PATH=${STRATA_BUILD_PLUGIN_DIR}"
    "STRATA_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    "STRATA_CLI=${CMAKE_BINARY_DIR}/bin/strata"
    "PYTHONDONTWRITEBYTECODE=1"
    "MPLBACKEND=Agg")
  if(STRATA_TEST_CORPUS_ENV)
    string(REPLACE ";" "" corpus_env "${STRATA_TEST_CORPUS_ENV}")
    list(APPEND strata_python_test_env "${corpus_env}")
  endif()
  if(STRATA_SANITIZE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
                    OUTPUT_VARIABLE strata_libasan OUTPUT_STRIP_TRAILING_WHITESPACE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libstdc++.so.6
                    OUTPUT_VARIABLE strata_libstdcxx OUTPUT_STRIP_TRAILING_WHITESPACE)
    list(APPEND strata_python_test_env "LD_PRELOAD=${strata_libasan}:${strata_libstdcxx}"
         "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1" "STRATA_SANITIZED=1")
  endif()
  foreach(test_file module grounder_plugin benchmark)
    add_test(NAME python_${test_file}
             COMMAND "${Python_EXECUTABLE}" -m pytest -q -s -p no:cacheprovider
                     "${CMAKE_CURRENT_SOURCE_DIR}/test/test_${test_file}.py")
    set_tests_properties(python_${test_file} PROPERTIES
      ENVIRONMENT "${strata_python_test_env}" TIMEOUT 1500 LABELS python)
  endforeach()
endif()
