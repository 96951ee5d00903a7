# The bridge's DDS types (ROS 2 wire names). Added from plugins/bridges/dds/CMakeLists.txt, so it
# is only configured when the DDS bridge is built. Produces the INTERFACE target strata_idl whose
# sources are the idlc-generated C files (C99; compiled as C).
set(strata_idl_files
  "${CMAKE_CURRENT_SOURCE_DIR}/builtin_interfaces.idl"
  "${CMAKE_CURRENT_SOURCE_DIR}/std_msgs.idl"
  "${CMAKE_CURRENT_SOURCE_DIR}/geometry_msgs.idl"
  "${CMAKE_CURRENT_SOURCE_DIR}/strata_msgs.idl")
idlc_generate(TARGET strata_idl
  FILES ${strata_idl_files}
  INCLUDES "${CMAKE_CURRENT_SOURCE_DIR}"
  DEFAULT_EXTENSIBILITY final)
install(FILES ${strata_idl_files} DESTINATION ${CMAKE_INSTALL_DATADIR}/strata/idl)
