# The Python module `swarmbox`: a pybind11 extension (_swarmbox) beside a small pure-Python package,
# built into build/python/ so that PYTHONPATH=build/python /usr/bin/python3 -c "import swarmbox" works.

# Debian's /usr/bin/python3: this machine may have another python3 earlier on PATH without numpy
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3 COMPONENTS Interpreter Development.Module Development.Embed)
if(Python_FOUND)
  find_package(pybind11 CONFIG)
endif()
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(FATAL_ERROR "swarmbox: the Python module needs Python 3's development files and pybind11 "
                      "(scripts/setup.sh installs python3-dev and python3-pybind11); configure with "
                      "-DSWARMBOX_PYTHON=OFF to build without it")
endif()

set(SWARMBOX_PYTHON_PACKAGE ${PROJECT_BINARY_DIR}/python/swarmbox)
pybind11_add_module(_swarmbox MODULE NO_EXTRAS  # no LTO: the bindings are not the hot path
  src/module.cpp
  src/allocator.cpp
  src/errors.cpp
  src/convert.cpp
  src/world_binding.cpp
  src/simulation_binding.cpp
  src/law_binding.cpp
  src/study_binding.cpp
  src/robot_models_binding.cpp
)
target_link_libraries(_swarmbox PRIVATE swarmbox)
target_compile_definitions(_swarmbox PRIVATE SWARMBOX_VERSION="${PROJECT_VERSION}")
swarmbox_warnings(_swarmbox)

# where `cmake --install` puts the package: prefix/lib/python3.X/dist-packages, on Debian's path for /usr/local
set(SWARMBOX_PYTHON_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages"
    CACHE STRING "where cmake --install puts the swarmbox Python package, relative to the prefix")
file(RELATIVE_PATH to_lib "/${SWARMBOX_PYTHON_INSTALL_DIR}/swarmbox" "/${CMAKE_INSTALL_LIBDIR}")
# a wheel (python/build_backend) puts the library inside the package: it says "$ORIGIN/lib" here
set(SWARMBOX_PYTHON_RPATH "$ORIGIN/${to_lib}" CACHE STRING "the installed module's rpath to libswarmbox")
set_target_properties(_swarmbox PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${SWARMBOX_PYTHON_PACKAGE}
                                           INSTALL_RPATH "${SWARMBOX_PYTHON_RPATH}")

# the pure-Python files and the extension's hand-kept type stubs (_swarmbox.pyi, checked against the
# built module by tests/python/test_stubs.py), copied beside the extension whenever they change
file(GLOB SWARMBOX_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/swarmbox/*.py
                                                  ${CMAKE_CURRENT_SOURCE_DIR}/swarmbox/*.pyi
                                                  ${CMAKE_CURRENT_SOURCE_DIR}/swarmbox/py.typed)
set(copies "")
foreach(file ${SWARMBOX_PYTHON_FILES})
  get_filename_component(name ${file} NAME)
  add_custom_command(OUTPUT ${SWARMBOX_PYTHON_PACKAGE}/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy ${file} ${SWARMBOX_PYTHON_PACKAGE}/${name}
                     DEPENDS ${file})
  list(APPEND copies ${SWARMBOX_PYTHON_PACKAGE}/${name})
endforeach()
add_custom_target(swarmbox_python_files ALL DEPENDS ${copies})

install(TARGETS _swarmbox LIBRARY DESTINATION ${SWARMBOX_PYTHON_INSTALL_DIR}/swarmbox)
install(FILES ${SWARMBOX_PYTHON_FILES} DESTINATION ${SWARMBOX_PYTHON_INSTALL_DIR}/swarmbox)

# the swarmbox program runs Python laws too (--plugin laws.py) in an interpreter of its own
target_sources(swarmbox_cli PRIVATE ${PROJECT_SOURCE_DIR}/src/cli/python_plugins.cpp)
target_link_libraries(swarmbox_cli PRIVATE pybind11::embed)
target_compile_definitions(swarmbox_cli PRIVATE SWARMBOX_EMBED_PYTHON
                                                SWARMBOX_PYTHON_INSTALL_DIR="${SWARMBOX_PYTHON_INSTALL_DIR}"
                                                SWARMBOX_PYTHON_EXECUTABLE="${Python_EXECUTABLE}")

set(SWARMBOX_PYTHON_BUILT ON PARENT_SCOPE)
set(SWARMBOX_PYTHON_EXECUTABLE ${Python_EXECUTABLE} PARENT_SCOPE)
