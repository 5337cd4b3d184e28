#include "glint/scene_build/report.hpp"

#include "glint/base/markup.hpp"

#include <fmt/format.h>

namespace glint::scene_build {
namespace {

using json = nlohmann::ordered_json;

std::string ratio(double a, double b) { return b > 0 ? fmt::format("{:.1f}×", a / b) : "–"; }

std::string num(const json& j) {
  if (j.is_number_integer() || j.is_number_unsigned()) return fmt::format("{}", j.get<uint64_t>());
  if (j.is_number()) return fmt::format("{:g}", j.get<double>());
  if (j.is_string()) return j.get<std::string>();
  return j.dump();
}

}  // namespace

std::string html_escape(const std::string& s) { return markup_escape(s); }

std::string report_html(const json& r) {
  const std::string scene = html_escape(r.value("scene", std::string()));
  std::string h;
  h += "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
  h += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
  h += fmt::format("<title>glint build: {}</title>\n", scene);
  // An empty icon: the browser asks for /favicon.ico otherwise (a console error on file://).
  h += "<link rel=\"icon\" href=\"data:,\">\n";
  h += "<style>\n"
       "body{font:14px/1.4 system-ui,sans-serif;margin:2em;color:#222;background:#fafafa}\n"
       "table{border-collapse:collapse;margin:0.5em 0 1.5em}\n"
       "td,th{border:1px solid #ccc;padding:2px 8px;text-align:right}\n"
       "th:first-child,td:first-child{text-align:left}\n"
       "figure{display:inline-block;margin:0 1em 1em 0;vertical-align:top}\n"
       "figcaption{font-size:12px;color:#555}\n"
       "img.level{image-rendering:pixelated;width:256px;height:192px;background:#000}\n"
       "img.view{image-rendering:pixelated}\n"
       ".placeholder{opacity:0.55}\n"
       "</style>\n</head>\n<body>\n";
  h += fmt::format("<h1>glint build: {}</h1>\n", scene);

  const json& t = r["totals"];
  const json& s = r["scene_build"];
  h += "<h2>Summary</h2>\n<table>\n";
  h += fmt::format("<tr><th>variants the scene needs</th><td>{}</td></tr>\n", num(t["needed"]));
  h += fmt::format("<tr><th>whole variant space of its {} materials</th><td>{}</td></tr>\n", num(t["materials"]),
                   num(t["space"]));
  h += fmt::format("<tr><th>space / needed</th><td>{}</td></tr>\n",
                   ratio(t["space"].get<double>(), t["needed"].get<double>()));
  h += fmt::format("<tr><th>modules</th><td>{}</td></tr>\n", num(s["modules"]));
  h += fmt::format("<tr><th>package bytes</th><td>{}</td></tr>\n", num(s["package_bytes"]));
  h += fmt::format("<tr><th>SPIR-V instructions (vertex + fragment functions)</th><td>{}</td></tr>\n",
                   num(s["spirv_instructions"]));
  h += fmt::format("<tr><th>probes</th><td>{}</td></tr>\n", num(s["probes"]));
  h += fmt::format("<tr><th>levels filtered / in the chains</th><td>{} / {}</td></tr>\n", num(s["levels_baked"]),
                   num(s["levels_total"]));
  h += fmt::format("<tr><th>texels filtered / full chains</th><td>{} / {} ({})</td></tr>\n", num(s["texels_baked"]),
                   num(s["texels_full"]),
                   ratio(s["texels_full"].get<double>(), std::max(1.0, s["texels_baked"].get<double>())));
  h += "</table>\n";

  if (r.contains("full_library")) {
    const json& f = r["full_library"];
    h += "<h2>Against a full-library build</h2>\n<table>\n<tr><th></th><th>scene</th><th>full library</th>"
         "<th>ratio</th></tr>\n";
    for (const char* k : {"variants", "modules", "package_bytes", "spirv_instructions"})
      h += fmt::format("<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n", k, num(s[k]), num(f[k]),
                       ratio(f[k].get<double>(), std::max(1.0, s[k].get<double>())));
    h += "</table>\n";
  }

  h += "<h2>Views</h2>\n";
  for (const auto& v : r["views"])
    h += fmt::format(
        "<figure><img class=\"view\" src=\"{0}\" width=\"{2}\" height=\"{3}\" alt=\"view {1}\">"
        "<figcaption>{1} ({2}×{3}) · <a href=\"{4}\">EXR</a></figcaption></figure>\n",
        html_escape(v["png"].get<std::string>()), html_escape(v["name"].get<std::string>()), num(v["width"]),
        num(v["height"]), html_escape(v["exr"].get<std::string>()));

  h += "<h2>Probes</h2>\n";
  for (const auto& p : r["probes"]) {
    const std::string name = html_escape(p["name"].get<std::string>());
    std::vector<int> baked = p["levels_baked"].get<std::vector<int>>();
    h += fmt::format("<h3>{}</h3>\n<p>{}² faces (the probe asks for {}²), {} levels; filtered: {}; served: {}. "
                     "<a href=\"{}\">KTX2</a></p>\n",
                     name, num(p["face_size"]), num(p["full_face_size"]), num(p["levels"]),
                     fmt::join(baked, " "), html_escape(fmt::format("{}", fmt::join(p["users"].get<std::vector<std::string>>(), ", "))),
                     html_escape(p["file"].get<std::string>()));
    int l = 0;
    for (const auto& src : p["previews"]) {
      const bool filtered = std::find(baked.begin(), baked.end(), l) != baked.end();
      h += fmt::format("<figure{}><img class=\"level\" src=\"{}\" alt=\"{} level {}\"><figcaption>level {}{}"
                       "</figcaption></figure>\n",
                       filtered ? "" : " class=\"placeholder\"", html_escape(src.get<std::string>()), name, l, l,
                       l == 0 ? " (captured)" : filtered ? " (filtered)" : " (placeholder: 2×2 box of the level above)");
      ++l;
    }
  }

  h += "<h2>Funnel</h2>\n<table>\n<tr><th>material</th><th>space</th><th>valid</th><th>needed</th></tr>\n";
  for (const auto& m : r["funnel"])
    h += fmt::format("<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
                     html_escape(m["material"].get<std::string>()), num(m["space"]), num(m["valid"]),
                     num(m["needed"]));
  h += fmt::format("<tr><th>all</th><th>{}</th><th>{}</th><th>{} unique</th></tr>\n</table>\n", num(t["space"]),
                   num(t["valid"]), num(t["needed"]));

  h += "<h2>Draws</h2>\n<table>\n<tr><th>draw</th><th>material</th><th>variant</th><th>lights</th>"
       "<th>precision</th><th>probe</th><th>levels</th></tr>\n";
  for (const auto& d : r["draws"])
    h += fmt::format("<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
                     html_escape(d["name"].get<std::string>()), html_escape(d["material"].get<std::string>()),
                     html_escape(d["variant"].get<std::string>()), num(d["lights"]),
                     html_escape(d["precision"].get<std::string>()), html_escape(d["probe"].get<std::string>()),
                     fmt::join(d["levels"].get<std::vector<int>>(), " "));
  h += "</table>\n<p>Timings are in <a href=\"timings.json\">timings.json</a>; report.json holds these figures.</p>\n";
  h += "</body>\n</html>\n";
  return h;
}

}  // namespace glint::scene_build
