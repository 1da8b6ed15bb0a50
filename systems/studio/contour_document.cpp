#include "systems/studio/contour_document.hpp"

#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "engine/core/atomic_file.hpp"
#include "engine/core/checked_json.hpp"
#include "engine/core/json_position.hpp"
#include "systems/contour/contour_extraction.hpp"
#include "systems/contour/skeleton_field.hpp"

namespace sks::contour {

namespace {

using nlohmann::json;

constexpr const char* format_name = "sketchstage-contour";
constexpr int format_version = 1;
constexpr double max_coordinate = 1.0e5;
constexpr double max_weight = 1.0e4;
constexpr std::size_t max_nodes = 100000;
constexpr std::size_t max_document_bytes = std::size_t{64} << 20;
// A JSON tree costs tens of bytes a value whatever the text takes: counted before it is built.
constexpr std::size_t max_document_values = std::size_t{1} << 22;
constexpr int max_rank = 1000;

using Reader = CheckedJson<json, DocumentError>;

Skeleton read_skeleton(const Reader& r, const json& root) {
  Skeleton s;
  const json& skeleton = r.member(root, "", "skeleton");
  const json& nodes = r.array(r.member(skeleton, "/skeleton", "nodes"), "/skeleton/nodes", 0, max_nodes);
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const std::string at = "/skeleton/nodes/" + std::to_string(i);
    SkeletonNode n;
    n.position.x = static_cast<float>(r.number_in(r.member(nodes[i], at, "x"), at + "/x", -max_coordinate, max_coordinate));
    n.position.y = static_cast<float>(r.number_in(r.member(nodes[i], at, "y"), at + "/y", -max_coordinate, max_coordinate));
    n.weight = static_cast<float>(r.number_in(r.member(nodes[i], at, "w"), at + "/w", 1e-3, max_weight));
    s.nodes.push_back(n);
  }
  const json& edges = r.array(r.member(skeleton, "/skeleton", "edges"), "/skeleton/edges", 0, 4 * max_nodes);
  const auto last = static_cast<std::int64_t>(s.nodes.size()) - 1;
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const std::string at = "/skeleton/edges/" + std::to_string(i);
    if (last < 0) r.fail(at, "an edge needs nodes");
    SkeletonEdge e;
    e.a = static_cast<std::uint32_t>(r.integer_in(r.member(edges[i], at, "a"), at + "/a", 0, last));
    e.b = static_cast<std::uint32_t>(r.integer_in(r.member(edges[i], at, "b"), at + "/b", 0, last));
    if (e.a == e.b) r.fail(at, "an edge joins node " + std::to_string(e.a) + " to itself");
    e.rank = static_cast<std::int32_t>(r.integer_in(r.member(edges[i], at, "rank"), at + "/rank", -max_rank, max_rank));
    if (const auto carve = edges[i].find("carve"); carve != edges[i].end()) {
      if (!carve->is_boolean()) r.fail(at + "/carve", "expected true or false");
      e.carves = carve->get<bool>();
    }
    s.edges.push_back(e);
  }
  s.revision = 1;
  return s;
}

// The stored contours are checked (a bad file is refused whole) but not trusted: the shape is
// extracted again from the skeleton.
void check_contours(const Reader& r, const json& root) {
  const json& contours = r.array(r.member(root, "", "contours"), "/contours", 0, max_nodes);
  for (std::size_t i = 0; i < contours.size(); ++i) {
    const std::string at = "/contours/" + std::to_string(i);
    const json& loop = r.array(contours[i], at, 0, 10 * max_nodes);
    for (std::size_t j = 0; j < loop.size(); ++j) {
      const std::string point = at + "/" + std::to_string(j);
      const json& xy = r.array(loop[j], point, 0, 2);
      if (xy.size() != 2) r.fail(point, "expected [x, y]");
      r.number_in(xy[0], point + "/0", -max_coordinate, max_coordinate);
      r.number_in(xy[1], point + "/1", -max_coordinate, max_coordinate);
    }
  }
}

json loops_to_json(const Contour& contour) {
  json loops = json::array();
  for (const ContourLoop& loop : contour.loops) {
    json points = json::array();
    for (const glm::vec2& p : loop.points) points.push_back({p.x, p.y});
    loops.push_back(std::move(points));
  }
  return loops;
}

bool point_in_loop(glm::vec2 p, const std::vector<glm::vec2>& loop) {
  bool inside = false;
  for (std::size_t i = 0, j = loop.size() - 1; i < loop.size(); j = i++) {
    const glm::vec2 a = loop[i];
    const glm::vec2 b = loop[j];
    if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) inside = !inside;
  }
  return inside;
}

void append_subpath(std::string& d, const std::vector<glm::vec2>& points) {
  char text[64];
  for (std::size_t i = 0; i < points.size(); ++i) {
    std::snprintf(text, sizeof text, "%s%.2f %.2f ", i == 0 ? "M" : "L", static_cast<double>(points[i].x),
                  static_cast<double>(points[i].y));
    d += text;
  }
  d += "Z ";
}

}  // namespace

Skeleton parse_document_skeleton(std::string_view json_text, const std::string& name) {
  // Refused before it is parsed: a JSON tree takes ten times its text or more.
  if (const std::string fault = json_over_limits(json_text, max_document_bytes, max_document_values, "a contour document");
      !fault.empty())
    throw DocumentError(name + ": " + fault);
  json root;
  try {
    root = json::parse(json_text.begin(), json_text.end());
  } catch (const json::parse_error& e) {
    // e.what() is "[json.exception.parse_error.101] parse error at line 1, column 48: DETAIL": keep the detail.
    const std::string what = e.what();
    const std::size_t column = what.find(", column ");
    const std::size_t detail = column == std::string::npos ? std::string::npos : what.find(": ", column);
    throw DocumentError(name + ": byte " + std::to_string(e.byte) + ": not valid JSON (" +
                        (detail == std::string::npos ? what : what.substr(detail + 2)) + ")");
  } catch (const json::exception& e) {
    // A number too large for a double, for one (found by fuzz_contour_document): named where it is.
    const std::string fault = number_overflow_fault(json_text, e.what());
    throw DocumentError(name + ": " + (fault.empty() ? std::string("not readable JSON: ") + e.what() : fault));
  }
  const Reader r(name);
  const json& format = r.member(root, "", "format");
  if (!format.is_string() || format.get<std::string>() != format_name)
    r.fail("/format", std::string("expected \"") + format_name + "\"");
  r.integer_in(r.member(root, "", "version"), "/version", format_version, format_version);
  Skeleton skeleton = read_skeleton(r, root);
  check_contours(r, root);
  return skeleton;
}

ContourDocument with_contour(Skeleton skeleton) {
  ContourDocument document;
  document.skeleton = std::move(skeleton);
  const SkeletonField field(document.skeleton);
  document.contour.loops = extract_contour(field, document.contour.spacing);
  document.contour.skeleton_revision = document.skeleton.revision;
  document.contour.source_edges = source_edges(document.skeleton);
  return document;
}

ContourDocument parse_document(std::string_view json_text, const std::string& name) {
  return with_contour(parse_document_skeleton(json_text, name));
}

std::string document_to_json(const ContourDocument& document) {
  json nodes = json::array();
  for (const SkeletonNode& n : document.skeleton.nodes) nodes.push_back({{"x", n.position.x}, {"y", n.position.y}, {"w", n.weight}});
  json edges = json::array();
  for (const SkeletonEdge& e : document.skeleton.edges) {
    json edge = {{"a", e.a}, {"b", e.b}, {"rank", e.rank}};
    if (e.carves) edge["carve"] = true;  // written only when set: documents without removal stay as they were
    edges.push_back(std::move(edge));
  }
  const json root = {{"format", format_name},
                     {"version", format_version},
                     {"skeleton", {{"nodes", nodes}, {"edges", edges}}},
                     {"contours", loops_to_json(document.contour)}};
  return root.dump(1) + "\n";
}

ContourDocument open_document(const std::string& path) {
  const std::vector<std::uint8_t> bytes = read_whole_file(path);
  return parse_document(std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size()), path);
}

void save_document(const ContourDocument& document, const std::string& path) {
  const std::string text = document_to_json(document);
  write_file_atomically(path, std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
}

std::string contour_to_svg(const Contour& contour, int width, int height) {
  std::string svg = "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + std::to_string(width) + "\" height=\"" +
                    std::to_string(height) + "\" viewBox=\"0 0 " + std::to_string(width) + " " + std::to_string(height) +
                    "\">\n";
  for (std::size_t outer = 0; outer < contour.loops.size(); ++outer) {
    const ContourLoop& loop = contour.loops[outer];
    if (loop.hole || loop.points.size() < 3) continue;
    std::string d;
    append_subpath(d, loop.points);
    for (const ContourLoop& hole : contour.loops)
      if (hole.hole && !hole.points.empty() && point_in_loop(hole.points[0], loop.points)) append_subpath(d, hole.points);
    d.pop_back();
    svg += "  <path fill=\"#1a1f29\" fill-rule=\"evenodd\" d=\"" + d + "\"/>\n";
  }
  return svg + "</svg>\n";
}

void export_svg(const Contour& contour, const std::string& path) {
  const std::string text = contour_to_svg(contour);
  write_file_atomically(path, std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
}

}  // namespace sks::contour
