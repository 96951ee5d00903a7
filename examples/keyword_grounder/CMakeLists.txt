# An out-of-tree Strata grounder: built against an installed SDK with
#   cmake -S examples/keyword_grounder -B build-example -DCMAKE_PREFIX_PATH=<strata install prefix>
cmake_minimum_required(VERSION 3.22)
project(strata_keyword_grounder LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)

find_package(strata 0.1 REQUIRED)
strata_add_plugin(keyword SOURCES keyword_grounder.cpp)
install(TARGETS keyword LIBRARY DESTINATION ${STRATA_PLUGIN_DIR})
