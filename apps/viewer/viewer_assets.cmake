# Included by apps/CMakeLists.txt: generates viewer_assets.cc (the viewer's files as string
# constants, see embed_assets.cmake) whenever a file of apps/viewer/ changes, and adds it to the
# cfplan tool. The viewer's scripts, in load order:
set(viewer_dir ${CMAKE_CURRENT_SOURCE_DIR}/viewer)
set(viewer_scripts
  ${viewer_dir}/src/scene_data.js
  ${viewer_dir}/src/parts.js
  ${viewer_dir}/src/picking.js
  ${viewer_dir}/src/plan_player.js
  ${viewer_dir}/src/graph_panel.js
  ${viewer_dir}/src/main.js)
set(viewer_vendor ${viewer_dir}/vendor/cfplan_vendor.min.js)
set(viewer_licences
  ${viewer_dir}/vendor/VERSIONS.txt ${viewer_dir}/vendor/LICENSE.three.txt
  ${viewer_dir}/vendor/LICENSE.cytoscape.txt)
list(JOIN viewer_scripts "+" viewer_scripts_joined)
list(JOIN viewer_licences "+" viewer_licences_joined)
set(viewer_assets_cc ${CMAKE_CURRENT_BINARY_DIR}/viewer_assets.cc)
add_custom_command(
  OUTPUT ${viewer_assets_cc}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${viewer_assets_cc}
          "-DASSETS=VendorScript=${viewer_vendor}|VendorLicences=${viewer_licences_joined}|Script=${viewer_scripts_joined}|Style=${viewer_dir}/src/viewer.css|Page=${viewer_dir}/src/page.html"
          -P ${viewer_dir}/embed_assets.cmake
  DEPENDS ${viewer_dir}/embed_assets.cmake ${viewer_scripts} ${viewer_vendor} ${viewer_licences}
          ${viewer_dir}/src/viewer.css ${viewer_dir}/src/page.html
  COMMENT "Embedding the browser viewer (apps/viewer/)"
  VERBATIM)
target_sources(cfplan PRIVATE ${viewer_assets_cc})
target_include_directories(cfplan PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
