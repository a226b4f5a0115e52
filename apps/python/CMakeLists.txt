# The `cfplan` Python module (pybind11 from Debian's pybind11-dev), built against Debian's
# /usr/bin/python3 unless Python3_EXECUTABLE says otherwise (a pyenv shim first on PATH would
# give a module for another interpreter, without Debian's numpy and pytest).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python the cfplan module is built for")
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(FATAL_ERROR "pybind11 not found: install Debian's pybind11-dev (bash scripts/setup.sh) "
                      "or configure with -DCFPLAN_BUILD_PYTHON=OFF")
endif()

pybind11_add_module(cfplan_python MODULE NO_EXTRAS python_module.cc python_scenario.cc)
set_target_properties(cfplan_python PROPERTIES
  OUTPUT_NAME cfplan
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python)
target_link_libraries(cfplan_python PRIVATE cfplan_all)

# Installed beside the library, in the folder Debian's python3 searches for a /usr/local prefix.
set(CFPLAN_PYTHON_INSTALL_DIR
    ${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages
    CACHE PATH "Where the cfplan Python module is installed (relative to the prefix)")
if(BUILD_SHARED_LIBS)
  # Finds the installed shared libraries from its own folder (CMakeLists.txt's install RPATH).
  if(IS_ABSOLUTE "${CFPLAN_PYTHON_INSTALL_DIR}")
    set(cfplan_python_dir "${CFPLAN_PYTHON_INSTALL_DIR}")
  else()
    set(cfplan_python_dir "${CMAKE_INSTALL_PREFIX}/${CFPLAN_PYTHON_INSTALL_DIR}")
  endif()
  file(RELATIVE_PATH cfplan_python_to_lib ${cfplan_python_dir} ${CMAKE_INSTALL_FULL_LIBDIR})
  string(REGEX REPLACE "/$" "" cfplan_python_to_lib "${cfplan_python_to_lib}")
  set_target_properties(cfplan_python PROPERTIES INSTALL_RPATH "$ORIGIN/${cfplan_python_to_lib}")
endif()
install(TARGETS cfplan_python LIBRARY DESTINATION ${CFPLAN_PYTHON_INSTALL_DIR})
