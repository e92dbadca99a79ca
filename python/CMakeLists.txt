# The Python module: the package's pure-Python files copied beside the extension module into
# build/<variant>/python/blobtex/, so that PYTHONPATH=build/<variant>/python imports it; and
# `cmake --install BUILD --component python` installs both into BLOBTEX_PYTHON_INSTALL_DIR.
file(GLOB sources CONFIGURE_DEPENDS src/*.cpp)
pybind11_add_module(blobtex_python MODULE ${sources})
set_target_properties(blobtex_python PROPERTIES
  OUTPUT_NAME _blobtex
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/blobtex)
target_link_libraries(blobtex_python PRIVATE blobtex yaml-cpp)
# Function references bind to the module's own definitions (no PLT between its own functions);
# data stays shared, which OpenVDB's registries of grid types rely on.
target_link_options(blobtex_python PRIVATE -Wl,-Bsymbolic-functions)

file(GLOB package_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/blobtex/*.py)
set(copied)
foreach(file ${package_files})
  get_filename_component(name ${file} NAME)
  set(target_file ${CMAKE_BINARY_DIR}/python/blobtex/${name})
  add_custom_command(OUTPUT ${target_file} DEPENDS ${file}
                     COMMAND ${CMAKE_COMMAND} -E copy ${file} ${target_file}
                     COMMENT "Copying python/blobtex/${name}")
  list(APPEND copied ${target_file})
endforeach()
add_custom_target(blobtex_python_package ALL DEPENDS ${copied})
add_dependencies(blobtex_python blobtex_python_package)

# By default the prefix's dist-packages for Debian's python3 (/usr/local/lib/python3.11/
# dist-packages, on its sys.path); a virtual environment's with
# -DBLOBTEX_PYTHON_INSTALL_DIR=$VIRTUAL_ENV/lib/python3.11/site-packages (docs/python.md).
set(BLOBTEX_PYTHON_INSTALL_DIR
    "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages" CACHE STRING
    "Where `cmake --install` puts the blobtex package (relative to the prefix, or absolute)")
# The meshing plugin (OpenVDB) beside the module, where the module looks for it first.
install(TARGETS blobtex_python blobtex_openvdb LIBRARY DESTINATION ${BLOBTEX_PYTHON_INSTALL_DIR}/blobtex
        COMPONENT python)
install(FILES ${package_files} DESTINATION ${BLOBTEX_PYTHON_INSTALL_DIR}/blobtex
        COMPONENT python)
