# The SDK: plugin interfaces, core value types and the helpers every plugin may use.
add_library(strata_sdk SHARED
  src/command_line.cpp
  src/executable_dir.cpp
  src/failure.cpp
  src/goal.cpp
  src/goal_grammar.cpp
  src/grounding_world.cpp
  src/input_file.cpp
  src/interfaces.cpp
  src/message_channels.cpp
  src/model_file.cpp
  src/parallel_for.cpp
  src/parameters.cpp
  src/py_random.cpp
  src/text.cpp
  src/value_types.cpp
  src/velocity_commands.cpp)
add_library(strata::sdk ALIAS strata_sdk)
target_include_directories(strata_sdk PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(strata_sdk PUBLIC cxx_std_20)
set_target_properties(strata_sdk PROPERTIES OUTPUT_NAME strata_sdk EXPORT_NAME sdk VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
install(TARGETS strata_sdk EXPORT strataTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY include/strata DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
