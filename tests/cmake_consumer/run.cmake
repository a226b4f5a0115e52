# ctest driver: install the build tree into a scratch prefix, then configure, build and run the
# consumer project against it twice: with the libraries alone (asserting that the package pulls in
# neither the cfplan tool's dependencies nor OMPL), and with the component sampling_ompl.
# Variables: BUILD_DIR, SOURCE_DIR, WORK_DIR, DATA_DIR, VERSION.
file(REMOVE_RECURSE "${WORK_DIR}")
execute_process(COMMAND ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${WORK_DIR}/prefix"
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(rc)
  message(FATAL_ERROR "cmake --install failed: ${rc}")
endif()
# The installed tool runs without LD_LIBRARY_PATH (a shared build: through its install RUNPATH).
execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=LD_LIBRARY_PATH
                        "${WORK_DIR}/prefix/bin/cfplan" --version
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc OR NOT out STREQUAL "cfplan ${VERSION}\n")
  string(STRIP "${out}${err}" out)
  message(FATAL_ERROR "the installed cfplan --version: exit ${rc}, \"${out}\", not \"cfplan ${VERSION}\"")
endif()
foreach(ompl OFF ON)
  set(build "${WORK_DIR}/build_ompl_${ompl}")
  execute_process(COMMAND ${CMAKE_COMMAND} -S "${SOURCE_DIR}" -B "${build}"
                          -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix -DCMAKE_BUILD_TYPE=Release
                          -DCONSUMER_OMPL=${ompl} -DCONSUMER_DATA_DIR=${DATA_DIR}
                  RESULT_VARIABLE rc)
  if(rc)
    message(FATAL_ERROR "configuring the consumer (CONSUMER_OMPL=${ompl}) failed: ${rc}")
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} --build "${build}" RESULT_VARIABLE rc)
  if(rc)
    message(FATAL_ERROR "building the consumer (CONSUMER_OMPL=${ompl}) failed: ${rc}")
  endif()
  execute_process(COMMAND "${build}/consumer" RESULT_VARIABLE rc)
  if(rc)
    message(FATAL_ERROR "the consumer (CONSUMER_OMPL=${ompl}) failed: ${rc}")
  endif()
endforeach()
