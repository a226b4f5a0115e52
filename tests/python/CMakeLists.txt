# pytest suite of the Python bindings (apps/python/), run with Debian's python3 against the built
# module. In the ASan+UBSan build the instrumented module runs inside the uninstrumented
# /usr/bin/python3: the sanitizer runtimes are preloaded (ASan must come first in the process),
# and leak detection is off for this test only, since LeakSanitizer would report the
# interpreter's and numpy's own allocations that live until exit (the library code the bindings
# call is leak-checked by the C++ and CLI tests).
set(python_environment
  "PYTHONPATH=${PROJECT_BINARY_DIR}/python" "CFPLAN_BINARY=$<TARGET_FILE:cfplan>"
  "CFPLAN_DATA_DIR=${PROJECT_SOURCE_DIR}/data" "PYTHONDONTWRITEBYTECODE=1")
if(CFPLAN_SANITIZE)
  # GCC ships the two runtimes apart; clang's shared ASan runtime holds UBSan's handlers too.
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    set(runtimes libclang_rt.asan-${CMAKE_SYSTEM_PROCESSOR}.so)
  else()
    set(runtimes libasan.so libubsan.so)
  endif()
  set(preload "")
  foreach(runtime ${runtimes})
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=${runtime}
                    OUTPUT_VARIABLE path OUTPUT_STRIP_TRAILING_WHITESPACE)
    if(NOT IS_ABSOLUTE "${path}")
      message(FATAL_ERROR "python_tests: ${CMAKE_CXX_COMPILER} has no ${runtime} to preload")
    endif()
    list(APPEND preload ${path})
  endforeach()
  list(JOIN preload ":" preload)
  list(APPEND python_environment "LD_PRELOAD=${preload}"
       "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
endif()
add_test(NAME python_tests
  COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python_tests PROPERTIES LABELS python TIMEOUT 600
  ENVIRONMENT "${python_environment}")
