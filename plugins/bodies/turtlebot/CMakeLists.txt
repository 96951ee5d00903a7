# The "turtlebot" body: Bullet physics on a URDF robot, closed-loop primitives, top-down video.
if(NOT STRATA_WITH_PHYSICS)
  return()
endif()
if(NOT STRATA_WITH_OPENCV)
  message(STATUS "turtlebot body: skipped (needs STRATA_WITH_OPENCV for its video)")
  return()
endif()

# The sanitizer build's -O1 rounds the controllers' arithmetic differently from -O2 (no fused
# multiply-adds), which moves the physics floors' marginal runs; -O2 keeps them as in release.
if(STRATA_SANITIZE)
  add_compile_options(-O2)
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet)
find_package(urdfdom REQUIRED)
# The joint-tree check before urdfdom reads the XML with the same parser urdfdom uses.
pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET tinyxml)

# The body's parts as one static library, shared by the plugin and its unit tests.
add_library(turtlebot_body_core STATIC
  src/controller_config.cpp
  src/diff_drive_controller.cpp
  src/drive_geometry.cpp
  src/odometry.cpp
  src/physics_world.cpp
  src/robot_description.cpp
  src/urdf_shape_checks.cpp
  src/state_discretiser.cpp
  src/top_down_renderer.cpp
  src/urdf_to_bullet.cpp)
target_include_directories(turtlebot_body_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(turtlebot_body_core PUBLIC strata::sdk PkgConfig::BULLET urdfdom::urdfdom_model Eigen3::Eigen
  opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio PRIVATE yaml-cpp PkgConfig::TINYXML)
set_target_properties(turtlebot_body_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

strata_add_plugin(turtlebot SOURCES src/turtlebot_body.cpp src/turtlebot_body_params.cpp LINK turtlebot_body_core ${CMAKE_DL_LIBS})
target_compile_definitions(turtlebot PRIVATE STRATA_TURTLEBOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

if(STRATA_WITH_TESTS)
  add_subdirectory(test)
endif()
