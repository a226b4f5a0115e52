#pragma once
// The browser viewer's files (apps/viewer/), embedded into the tool at build time by
// apps/viewer/embed_assets.cmake, so that `cfplan view` needs no installed share folder.

#include <string_view>

namespace cfplan::app {

/// apps/viewer/vendor/cfplan_vendor.min.js: three.js 0.187.0 (OrbitControls, GLTFLoader) and
/// cytoscape.js 3.35.1, one IIFE that defines the global `CfplanVendor`.
std::string_view ViewerVendorScript();
/// The MIT licences of the bundled code (vendor/LICENSE.*.txt), and vendor/VERSIONS.txt.
std::string_view ViewerVendorLicences();
/// The viewer's own scripts (apps/viewer/src/*.js), concatenated in load order.
std::string_view ViewerScript();
/// The viewer's style sheet (apps/viewer/src/viewer.css).
std::string_view ViewerStyle();
/// The page (apps/viewer/src/page.html) with the placeholders ViewerHtml fills.
std::string_view ViewerPage();

}  // namespace cfplan::app
