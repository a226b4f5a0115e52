cmake_minimum_required(VERSION 3.22)
project(cfplan VERSION 0.2.0 LANGUAGES CXX)

# cfplan: contact-motion planning between two rigid polyhedra.
# Modules (one library target each): core <- sampling, graph <- planning <- apps.

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CFPLAN_BUILD_TESTS "Build the GoogleTest suite" ON)
option(CFPLAN_BUILD_BENCHMARKS "Build the Google Benchmark targets" ON)
option(CFPLAN_BUILD_PYTHON "Build the cfplan Python module (pybind11, Debian's python3)" ON)
option(CFPLAN_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(CFPLAN_WERROR "Treat warnings as errors" OFF)
option(CFPLAN_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only; implies CFPLAN_SANITIZE)" OFF)

add_compile_options(-Wall -Wextra)
# No code reads errno after a math function: without it, std::sqrt is one instruction instead of
# one with a call for negative arguments (the event searches take square roots per element pair).
# The results are the same (IEEE 754): bench sample's samples_digest is unchanged on every row.
add_compile_options(-fno-math-errno)
if(CFPLAN_WERROR)
  add_compile_options(-Werror)
endif()
if(CFPLAN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "CFPLAN_FUZZ=ON needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  set(CFPLAN_SANITIZE ON CACHE BOOL "" FORCE)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(CFPLAN_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # Eigen assumes glibc's malloc is 16-byte aligned except under AddressSanitizer, where it
  # switches to its own offset-storing aligned allocator. The prebuilt libraries we link (OMPL)
  # were compiled with the plain one, and the inline aligned_malloc/aligned_free of the two
  # configurations collide at link time: memory malloc()-ed in libompl is then freed by ours
  # ("free on address which was not malloc()-ed"). Keep the prebuilt libraries' choice.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
# A shared build's installed binaries find the installed libraries without LD_LIBRARY_PATH: the
# tool's RUNPATH is the way from bin/ to lib/; the libraries' is their own folder
# (cfplan_add_module) and the Python module's the way from its folder (apps/python). Set before
# any target is created; the build tree keeps CMake's absolute build RPATH.
if(BUILD_SHARED_LIBS)
  file(RELATIVE_PATH cfplan_bin_to_lib ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR})
  set(CMAKE_INSTALL_RPATH "$ORIGIN/${cfplan_bin_to_lib}")
endif()
include(CfplanDependencies)
include(CfplanModule)

add_subdirectory(core)
add_subdirectory(sampling)
add_subdirectory(graph)
add_subdirectory(planning)
add_subdirectory(apps)

# Umbrella target: everything an embedding tool needs.
add_library(cfplan_all INTERFACE)
add_library(cfplan::cfplan ALIAS cfplan_all)
set_target_properties(cfplan_all PROPERTIES EXPORT_NAME cfplan)
target_link_libraries(cfplan_all INTERFACE cfplan_core cfplan_sampling cfplan_graph cfplan_planning)

include(CfplanInstall)

if(CFPLAN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
elseif(CFPLAN_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
