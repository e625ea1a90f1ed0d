# The `tadell` Python module: the compiled part _tadell (this directory's
# *.cc, over the same static libraries as the CLI) and the pure-Python
# package python/tadell/, both placed in ${CMAKE_BINARY_DIR}/python/tadell so
# that PYTHONPATH=build/python imports it from the build tree, and installed
# by `cmake --install` into TADELL_PYTHON_INSTALL_DIR (relative to the prefix).
file(GLOB module_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
# NO_EXTRAS: no link-time optimisation of the bindings (GCC's LTO warns about
# serial LTRANS jobs, and the time is in the libraries, which are not LTO
# objects anyway); hidden visibility, as pybind11 wants, set here instead.
pybind11_add_module(_tadell NO_EXTRAS ${module_sources})
target_link_libraries(_tadell PRIVATE tadell_lib tadell_warnings)
# Eigen's and pybind11's headers are not ours: no -Werror on their warnings.
target_include_directories(_tadell SYSTEM PRIVATE ${pybind11_INCLUDE_DIRS})
set(package_dir ${CMAKE_BINARY_DIR}/python/tadell)
set_target_properties(_tadell PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${package_dir}
  UNITY_BUILD OFF CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)

file(GLOB package_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tadell/*.py
  ${CMAKE_CURRENT_SOURCE_DIR}/tadell/*.pyi ${CMAKE_CURRENT_SOURCE_DIR}/tadell/py.typed)
set(copied)
foreach(file IN LISTS package_files)
  get_filename_component(name ${file} NAME)
  add_custom_command(OUTPUT ${package_dir}/${name}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${file} ${package_dir}/${name}
    DEPENDS ${file} VERBATIM)
  list(APPEND copied ${package_dir}/${name})
endforeach()
add_custom_target(tadell_python ALL DEPENDS ${copied} _tadell)

set(TADELL_PYTHON_INSTALL_DIR
  "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages"
  CACHE STRING "Where cmake --install puts the tadell package, relative to the prefix")
install(TARGETS _tadell LIBRARY DESTINATION ${TADELL_PYTHON_INSTALL_DIR}/tadell)
install(FILES ${package_files} DESTINATION ${TADELL_PYTHON_INSTALL_DIR}/tadell)
