add_executable(tadell tadell.cc commands.cc)
target_link_libraries(tadell PRIVATE tadell_lib CLI11::CLI11 tadell_warnings)
set_target_properties(tadell PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
