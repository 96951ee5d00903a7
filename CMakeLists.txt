cmake_minimum_required(VERSION 3.22)
project(strata VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(STRATA_WITH_PHYSICS "Build the Bullet Turtlebot body" ON)
option(STRATA_WITH_DDS "Build the Cyclone DDS bridge" ON)
option(STRATA_WITH_OPENCV "Render PNG and video with OpenCV" ON)
option(STRATA_WITH_TESTS "Build the tests" ON)
option(STRATA_WITH_BENCHMARKS "Build the Google Benchmark programs" ON)
option(STRATA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(STRATA_FUZZ "Build libFuzzer targets (needs clang)" OFF)
# Unity builds compile each target's sources in batches: a clean build in about half the time
# (measured), at the cost of recompiling a batch when one of its files changes.
option(STRATA_UNITY_BUILD "Compile each target's sources in batches (faster clean builds)" ON)
set(CMAKE_UNITY_BUILD ${STRATA_UNITY_BUILD})
option(STRATA_WITH_PYTHON "Build the strata Python module and the python grounder plugin" ON)

include(GNUInstallDirs)
set(STRATA_PLUGIN_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/strata/plugins")
# Plugins built in this tree land in one folder, so the runtime finds them without installing.
set(STRATA_BUILD_PLUGIN_DIR "${CMAKE_BINARY_DIR}/plugins")
file(MAKE_DIRECTORY "${STRATA_BUILD_PLUGIN_DIR}")

if(STRATA_SANITIZE)
  # -O1 with line tables: a third of -O2 -g's compile time under the sanitizers (measured), and
  # reports still name file:line.
  set(CMAKE_C_FLAGS_RELWITHDEBINFO "-O1 -g1 -DNDEBUG")
  set(CMAKE_CXX_FLAGS_RELWITHDEBINFO "-O1 -g1 -DNDEBUG")
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
add_compile_options(-Wall -Wextra)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # GCC 12 false positives inside Eigen and std::string.
  add_compile_options(-Wno-maybe-uninitialized -Wno-restrict)
endif()
# AVX2/FMA pays for the neural grounders; every machine of this kind has it.
add_compile_options(-mavx2 -mfma)

find_package(Threads REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
if(STRATA_WITH_OPENCV)
  find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs videoio)
endif()

if(STRATA_WITH_PYTHON)
  # Debian's interpreter (with its numpy and pytest), not whichever python3 comes first on PATH.
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module Development.Embed)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.10 REQUIRED CONFIG)
endif()

include(cmake/StrataPlugin.cmake)
include(cmake/StrataLibrary.cmake)
add_custom_target(strata_plugins)

# The paper's corpus is read in place; tests that need it skip where it is absent.
get_filename_component(STRATA_DEFAULT_CORPUS "${PROJECT_SOURCE_DIR}/../shared/data/glamdp" ABSOLUTE)
set(STRATA_TEST_CORPUS_ENV "")
if(DEFINED ENV{STRATA_CORPUS})
  set(STRATA_TEST_CORPUS_ENV "STRATA_CORPUS=$ENV{STRATA_CORPUS};")
elseif(EXISTS "${STRATA_DEFAULT_CORPUS}/L0.en")
  set(STRATA_TEST_CORPUS_ENV "STRATA_CORPUS=${STRATA_DEFAULT_CORPUS};")
endif()

# Testing is set up before any folder, since plugin folders hold their own tests.
if(STRATA_WITH_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

# The layers, lowest first; each folder is one library and includes only the ones before it
# (tests/layering checks this). Plugins build on the SDK and the libraries they name.
add_subdirectory(interfaces)
add_subdirectory(domain)
add_subdirectory(evaluation)
add_subdirectory(runtime)
add_subdirectory(cli)
if(STRATA_WITH_PYTHON)
  add_subdirectory(python)
endif()
add_subdirectory(plugins)
if(STRATA_WITH_TESTS)
  add_subdirectory(tests)
endif()
if(STRATA_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

# Package for out-of-tree plugins: find_package(strata) + strata_add_plugin().
include(CMakePackageConfigHelpers)
install(EXPORT strataTargets NAMESPACE strata:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/strata)
configure_package_config_file(cmake/strataConfig.cmake.in
  "${CMAKE_CURRENT_BINARY_DIR}/strataConfig.cmake"
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/strata
  PATH_VARS STRATA_PLUGIN_INSTALL_DIR)
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/strataConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/strataConfig.cmake"
              "${CMAKE_CURRENT_BINARY_DIR}/strataConfigVersion.cmake"
              cmake/StrataPlugin.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/strata)
install(DIRECTORY worlds robots corpus DESTINATION ${CMAKE_INSTALL_DATADIR}/strata)
