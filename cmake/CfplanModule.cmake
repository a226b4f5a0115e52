# cfplan_add_module(NAME <module> [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# One library target per module folder: sources are <module>/src/*.cc, public headers live in
# <module>/include/cfplan/<module>/ and are included by full path.
function(cfplan_add_module)
  cmake_parse_arguments(M "" "NAME" "PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc)
  add_library(cfplan_${M_NAME} ${sources})
  add_library(cfplan::${M_NAME} ALIAS cfplan_${M_NAME})
  # Installed shared libraries find one another in their own folder (ignored when static).
  set_target_properties(cfplan_${M_NAME} PROPERTIES EXPORT_NAME ${M_NAME} INSTALL_RPATH "$ORIGIN")
  target_include_directories(cfplan_${M_NAME} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(cfplan_${M_NAME} PUBLIC ${M_PUBLIC_DEPS} PRIVATE ${M_PRIVATE_DEPS})
endfunction()
