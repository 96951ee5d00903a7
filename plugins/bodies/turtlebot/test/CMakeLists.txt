# Tests of the turtlebot body: its parts directly, the plugin through the real loader.
find_package(GTest REQUIRED)
include(GoogleTest)

strata_add_test(turtlebot_model_test
  SOURCES test_robot_description.cpp test_controller_config.cpp test_state_discretiser.cpp
  LINK turtlebot_body_core
  LABELS turtlebot)
target_compile_definitions(turtlebot_model_test PRIVATE
  TURTLEBOT_TEST_ROBOT_DIR="${PROJECT_SOURCE_DIR}/robots/turtlebot")

strata_add_test(turtlebot_physics_test
  SOURCES test_physics_drive.cpp test_primitives.cpp test_support.cpp
  PLUGINS turtlebot
  LINK turtlebot_body_core
  LABELS turtlebot)
target_compile_definitions(turtlebot_physics_test PRIVATE
  TURTLEBOT_TEST_ROBOT_DIR="${PROJECT_SOURCE_DIR}/robots/turtlebot")

strata_add_test(turtlebot_navigation_test
  SOURCES test_navigation.cpp test_support.cpp
  PLUGINS turtlebot
  LINK turtlebot_body_core
  LABELS turtlebot)
target_compile_definitions(turtlebot_navigation_test PRIVATE
  TURTLEBOT_TEST_ROBOT_DIR="${PROJECT_SOURCE_DIR}/robots/turtlebot")

# End to end through Session with the AMDP/BRTDP planner plugins (built first as dependencies).
strata_add_test(turtlebot_session_test
  SOURCES test_session.cpp test_four_rooms.cpp
  PLUGINS turtlebot amdp brtdp lifted
  LABELS turtlebot)
