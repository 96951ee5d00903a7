# The "python" grounder: hosts a user's Python class (see README, "Python"). Needs the
# interpreter's development files (python3-dev) and pybind11 (pybind11-dev).
if(NOT STRATA_WITH_PYTHON)
  return()
endif()
strata_add_plugin(python
  SOURCES src/python_grounder.cpp src/python_interpreter.cpp src/python_values.cpp
  LINK pybind11::embed ${CMAKE_DL_LIBS})
target_include_directories(python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
# The interpreter library by its soname, to make it global before extension modules load.
get_filename_component(strata_libpython_real "${Python_LIBRARIES}" REALPATH)
get_filename_component(strata_libpython_name "${strata_libpython_real}" NAME)
target_compile_definitions(python PRIVATE STRATA_LIBPYTHON_SONAME="${strata_libpython_name}")
