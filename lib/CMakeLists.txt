configure_file(core/version.cc.in ${CMAKE_CURRENT_BINARY_DIR}/version.cc @ONLY)

file(GLOB_RECURSE TADELL_LIB_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(tadell_lib STATIC ${TADELL_LIB_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/version.cc)
target_include_directories(tadell_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(tadell_lib PUBLIC EIGEN_MPL2_ONLY
  PRIVATE TADELL_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
target_link_libraries(tadell_lib
  PUBLIC Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json spdlog::spdlog Threads::Threads
  PRIVATE tadell_warnings)
