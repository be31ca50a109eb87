# diffloc's Python module (`import diffloc`), pybind11 over the static libraries (which the
# top-level CMakeLists builds position-independent for it). Debian's interpreter is the one whose
# packages (python3-numpy, python3-pytest, python3-pybind11) scripts/install-deps.sh installs; an
# interpreter earlier on PATH (pyenv, a venv) would not see them.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 CONFIG REQUIRED)

pybind11_add_module(diffloc_python NO_EXTRAS
  module.cpp
  convert.cpp
  mesh_bindings.cpp
  scenario_bindings.cpp
  tables.cpp
  localizer_bindings.cpp
)
# The module is `diffloc`, importable from this build folder (PYTHONPATH=build/…/python).
set_target_properties(diffloc_python PROPERTIES OUTPUT_NAME diffloc
                      LIBRARY_OUTPUT_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
target_compile_definitions(diffloc_python PRIVATE DIFFLOC_VERSION="${PROJECT_VERSION}")
target_link_libraries(diffloc_python PRIVATE diffloc::bench diffloc::warnings)

set(DIFFLOC_PYTHON_INSTALL_DIR
    "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE PATH "Where `cmake --install` puts the module, relative to the prefix")
install(TARGETS diffloc_python LIBRARY DESTINATION "${DIFFLOC_PYTHON_INSTALL_DIR}")

if(DIFFLOC_BUILD_TESTS)
  add_test(NAME python_module
           COMMAND "${Python3_EXECUTABLE}" -m pytest -q -p no:cacheprovider
                   "${CMAKE_CURRENT_SOURCE_DIR}/tests")
  set_tests_properties(python_module PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};DIFFLOC_CLI=$<TARGET_FILE:diffloc>"
    TIMEOUT 900)
endif()
