#include "tour/tour_page.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <utility>

#include "reference/export/fine_sheet_quads.h"

namespace hexproof::tour {

nlohmann::json stop_json(const Stop& stop, const Highlight& highlight, const std::vector<std::string>& names,
                         std::size_t k, nlohmann::json surfaces) {
  const StopText& t = stop.text;
  nlohmann::json j{
      {"name", stop.name},
      {"title", t.title},
      {"sentence", t.sentence},
      {"explain", t.explain},
      {"look", t.look},
      {"try", t.try_this},
      {"cite", t.cite},
      {"position", k + 1},
      {"count", names.size()},
      {"index", "index.html"},
      {"highlight",
       {{"sheets", highlight.sheets},
        {"check", highlight.check},
        {"fineSheets", highlight.fine_sheets},
        {"feature", highlight.feature_kind.empty()
                        ? nlohmann::json(nullptr)
                        : nlohmann::json{{"kind", highlight.feature_kind}, {"id", highlight.feature_index}}}}},
      {"surfaces", std::move(surfaces)}};
  j["prev"] = k > 0 ? nlohmann::json(names[k - 1] + ".html") : nlohmann::json(nullptr);
  j["next"] = k + 1 < names.size() ? nlohmann::json(names[k + 1] + ".html") : nlohmann::json(nullptr);
  return j;
}

nlohmann::json fine_sheet_surfaces(const Analysis& an, const std::vector<std::uint32_t>& fine_sheets) {
  nlohmann::json out = nlohmann::json::array();
  for (std::uint32_t s : fine_sheets) {
    std::vector<double> quads;
    append_fine_sheet_quads(an.mesh(), an.fine_dual(), s, quads);
    out.push_back({{"sheet", s}, {"quads", quads}});
  }
  return out;
}


namespace {

struct ProjectedQuad {
  double depth;
  std::array<double, 8> xy;
  bool lit;
};

// View direction (1, 0.8, 1.3) as the explorer's first view: screen axes u (right), w (up).
std::array<double, 3> project(const Point3& p) {
  const double n = std::sqrt(1.0 + 0.64 + 1.69);
  const double dx = 1.0 / n, dy = 0.8 / n, dz = 1.3 / n;
  // u = z_up x d normalised; w = d x u.
  const double ul = std::hypot(dx, dy);
  const double ux = -dy / ul, uy = dx / ul;
  const double wx = -dz * uy, wy = dz * ux, wz = dx * uy - dy * ux;
  return {p.x * ux + p.y * uy, p.x * wx + p.y * wy + p.z * wz, p.x * dx + p.y * dy + p.z * dz};
}

}  // namespace

std::string thumbnail_svg(const HexMesh& mesh, const Topology& topo, const std::vector<std::uint8_t>& lit_hexes) {
  std::vector<ProjectedQuad> quads;
  double lo_u = std::numeric_limits<double>::max(), hi_u = -lo_u, lo_w = lo_u, hi_w = -lo_u;
  for (FaceId f : topo.faces()) {
    if (!topo.face_on_boundary(f)) continue;
    ProjectedQuad q{0, {}, false};
    const auto vs = topo.face_vertices(f);
    for (int k = 0; k < 4; ++k) {
      const auto p = project(mesh.point(vs[k]));
      q.xy[2 * k] = p[0];
      q.xy[2 * k + 1] = p[1];
      q.depth += p[2];
      lo_u = std::min(lo_u, p[0]), hi_u = std::max(hi_u, p[0]);
      lo_w = std::min(lo_w, p[1]), hi_w = std::max(hi_w, p[1]);
    }
    const std::uint32_t h = topo.face_halffaces(f)[0].hex().value;
    q.lit = h < lit_hexes.size() && lit_hexes[h] != 0;
    quads.push_back(q);
  }
  // Farthest first (smaller depth is farther from the viewer along d); ties by face order.
  std::stable_sort(quads.begin(), quads.end(),
                   [](const ProjectedQuad& a, const ProjectedQuad& b) { return a.depth < b.depth; });
  const double size = 120, margin = 4;
  const double scale = (size - 2 * margin) / std::max({hi_u - lo_u, hi_w - lo_w, 1e-12});
  std::string out = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"120\" height=\"120\" viewBox=\"0 0 120 120\">";
  char buf[64];
  for (const ProjectedQuad& q : quads) {
    out += q.lit ? "<path fill=\"#f4a259\" stroke=\"#7a4a1c\" stroke-width=\"0.5\" d=\"M"
                 : "<path fill=\"#c9d3de\" stroke=\"#55606d\" stroke-width=\"0.5\" d=\"M";
    for (int k = 0; k < 4; ++k) {
      const double x = margin + (q.xy[2 * k] - lo_u) * scale + ((size - 2 * margin) - (hi_u - lo_u) * scale) / 2;
      const double y =
          size - margin - (q.xy[2 * k + 1] - lo_w) * scale - ((size - 2 * margin) - (hi_w - lo_w) * scale) / 2;
      std::snprintf(buf, sizeof buf, "%s%.1f %.1f", k ? " L" : "", x, y);
      out += buf;
    }
    out += "Z\"/>";
  }
  return out + "</svg>";
}

std::string index_html(const std::vector<IndexEntry>& entries) {
  std::string out =
      "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
      "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; style-src 'unsafe-inline'\">\n"
      "<title>hexproof tour of the hex dual</title>\n<style>"
      "body{font:15px/1.45 system-ui,sans-serif;max-width:56em;margin:2em auto;padding:0 1em;color:#1d232a}"
      "ol{list-style:none;padding:0}li{display:flex;gap:1em;align-items:center;border-bottom:1px solid #dde3ea;"
      "padding:.6em 0}li svg{flex:none;background:#f6f8fa;border-radius:6px}a{color:#1f5fa8;font-weight:600}"
      ".cite{color:#667;font-size:90%}</style>\n</head>\n<body>\n"
      "<h1>A tour of the hex dual</h1>\n"
      "<p>Small generated meshes, one idea each about the sheets and chords of hex meshes ([SJ08]) and the "
      "structure built on them ([Xu18]). Every page is the hexproof explorer with a text panel; each links the "
      "next.</p>\n<ol id=\"stops\">\n";
  for (std::size_t k = 0; k < entries.size(); ++k) {
    const IndexEntry& e = entries[k];
    out += "<li data-stop=\"" + html_escape(e.name) + "\">" + e.thumbnail_svg + "<div><a href=\"" +
           html_escape(e.name) + ".html\">" + std::to_string(k + 1) + ". " + html_escape(e.title) + "</a><br>" +
           html_escape(e.sentence) + " <span class=\"cite\">" + html_escape(e.cite) + "</span></div></li>\n";
  }
  return out + "</ol>\n</body>\n</html>\n";
}

}  // namespace hexproof::tour
