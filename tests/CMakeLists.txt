find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB_RECURSE TADELL_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
add_executable(tadell_tests ${TADELL_TEST_SOURCES})
target_link_libraries(tadell_tests PRIVATE tadell_lib GTest::gtest GTest::gtest_main tadell_warnings)
target_compile_definitions(tadell_tests PRIVATE TADELL_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  TADELL_BINARY="$<TARGET_FILE:tadell>")
add_dependencies(tadell_tests tadell)
gtest_discover_tests(tadell_tests DISCOVERY_TIMEOUT 60)
