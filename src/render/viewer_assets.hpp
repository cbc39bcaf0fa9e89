// The files of the viewer page, embedded by the build (viewer/embed.cmake into
// build/viewer/viewer_assets.cpp): the page's template, script and style from viewer/, and
// three.js from npm. Private to src/render/html_view.cpp.
#pragma once

#include <string>
#include <string_view>

namespace sharplines::detail {

struct ViewerAssets {
  std::string html, js, css;
  std::string three;           // three.module.min.js; empty when npm could not fetch it
  std::string orbit_controls;  // examples/jsm/controls/OrbitControls.js
  std::string three_version;
  std::string missing;         // why three is empty ("" when it is not)
};

const ViewerAssets& viewer_assets();

}  // namespace sharplines::detail
