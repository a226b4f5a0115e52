# Tests of `cfplan view`: the CLI end to end (GoogleTest), the page in headless Chromium
# (browser_test.py, Debian's chromium), and the page sizes of every bundled scenario.
add_executable(viewer_tests view_cli_test.cc)
target_link_libraries(viewer_tests PRIVATE cfplan_test_utilities GTest::gtest_main)
add_dependencies(viewer_tests cfplan)
gtest_discover_tests(viewer_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS viewer)

if(NOT DEFINED Python3_EXECUTABLE)
  find_package(Python3 REQUIRED COMPONENTS Interpreter)
endif()
set(viewer_work ${CMAKE_CURRENT_BINARY_DIR})
# The instrumented build checks the page in the browser on a 30-CF graph (the full one takes
# minutes).
if(CFPLAN_SANITIZE)
  set(browser_arguments --max-nodes 30)
endif()
# The screenshot this test takes is the one committed as apps/viewer/screenshot.png.
add_test(NAME viewer_browser
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/browser_test.py
          --cfplan $<TARGET_FILE:cfplan> --data ${PROJECT_SOURCE_DIR}/data
          --work ${viewer_work}/browser ${browser_arguments})
set_tests_properties(viewer_browser PROPERTIES LABELS viewer TIMEOUT 600 COST 500
  ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")

# Sizes with the default (full) graphs, in the optimised build only: a page's size does not depend
# on the instrumentation, and the plan, graph and view paths it runs are checked under the
# sanitizers by the CLI tests and viewer_browser (under ASan it took ten minutes, a third of CI).
# (COST: the two longest tests of the suite start first and run beside the rest.)
if(NOT CFPLAN_SANITIZE)
  add_test(NAME viewer_sizes
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/size_test.py
            --cfplan $<TARGET_FILE:cfplan> --data ${PROJECT_SOURCE_DIR}/data
            --work ${viewer_work}/sizes)
  set_tests_properties(viewer_sizes PROPERTIES LABELS viewer TIMEOUT 900 COST 1000
    ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
endif()
