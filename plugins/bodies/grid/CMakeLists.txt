# The "grid" body: the exact discrete Cleanup World dynamics, with an optional seeded slip.
strata_add_plugin(grid SOURCES src/grid_body.cpp src/grid_body_params.cpp LINK strata::domain)
target_include_directories(grid PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)

if(STRATA_WITH_TESTS)
  add_subdirectory(test)
endif()
