// Purpose: the step viewer's script and style sheet, embedded at build time from
// reports/viewer/viewer.js and viewer.css (CMake writes viewer_assets.cpp from
// viewer_assets.cpp.in), so the page needs no file beside it.
#pragma once

#include <string_view>

namespace surecover::reports {

std::string_view viewer_script();  // reports/viewer/viewer.js
std::string_view viewer_style();   // reports/viewer/viewer.css

}  // namespace surecover::reports
