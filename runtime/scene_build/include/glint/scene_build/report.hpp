// OUT/report.html of a scene build: the views, each probe's chain level by
// level, the funnel and the savings, from the report.json document. One
// self-contained page: inline CSS, no scripts, every image a relative link
// into OUT. Pure: JSON in, HTML text out.
#pragma once

#include <string>

#include <nlohmann/json.hpp>

namespace glint::scene_build {

std::string report_html(const nlohmann::ordered_json& report);

// "&", "<", ">", '"' escaped for HTML text and attribute values.
std::string html_escape(const std::string& s);

}  // namespace glint::scene_build
