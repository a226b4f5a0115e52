# pytest suite of the Python bindings (apps/python/), run with Debian's python3 against the built
# module. Under ASan+UBSan the module is not built (see apps/CMakeLists.txt): loading an
# instrumented extension into an uninstrumented /usr/bin/python3 needs the sanitizer runtimes
# preloaded and reports CPython's own allocations as leaks, so the sanitizer run covers the same
# library code through the C++ and CLI tests instead.
add_test(NAME python_tests
  COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python_tests PROPERTIES
  LABELS python
  TIMEOUT 600
  ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;CFPLAN_BINARY=$<TARGET_FILE:cfplan>;CFPLAN_DATA_DIR=${PROJECT_SOURCE_DIR}/data;PYTHONDONTWRITEBYTECODE=1")
