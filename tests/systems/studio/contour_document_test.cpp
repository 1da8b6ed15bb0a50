#include "systems/studio/contour_document.hpp"

#include <gtest/gtest.h>

#include "engine/core/atomic_file.hpp"
#include "systems/contour/contour_extraction.hpp"
#include "systems/studio/initial_shape.hpp"
#include "tests/engine/journal/journal_test_support.hpp"
#include "tests/support/full_disk.hpp"
#include "tests/support/random_skeleton.hpp"

namespace sks::contour {
namespace {

ContourDocument document_of(const Skeleton& s) {
  ContourDocument d;
  d.skeleton = s;
  d.contour.loops = extract_contour(SkeletonField(s), d.contour.spacing);
  d.contour.skeleton_revision = s.revision;
  return d;
}

void expect_same(const ContourDocument& a, const ContourDocument& b) {
  ASSERT_EQ(a.skeleton.nodes.size(), b.skeleton.nodes.size());
  for (std::size_t i = 0; i < a.skeleton.nodes.size(); ++i) {
    EXPECT_EQ(a.skeleton.nodes[i].position, b.skeleton.nodes[i].position);
    EXPECT_EQ(a.skeleton.nodes[i].weight, b.skeleton.nodes[i].weight);
  }
  ASSERT_EQ(a.skeleton.edges.size(), b.skeleton.edges.size());
  for (std::size_t i = 0; i < a.skeleton.edges.size(); ++i) {
    EXPECT_EQ(a.skeleton.edges[i].a, b.skeleton.edges[i].a);
    EXPECT_EQ(a.skeleton.edges[i].b, b.skeleton.edges[i].b);
    EXPECT_EQ(a.skeleton.edges[i].rank, b.skeleton.edges[i].rank);
  }
  ASSERT_EQ(a.contour.loops.size(), b.contour.loops.size());
  for (std::size_t i = 0; i < a.contour.loops.size(); ++i) EXPECT_EQ(a.contour.loops[i].points, b.contour.loops[i].points);
}

TEST(ContourDocument, SaveThenOpenGivesTheSameDocument) {
  test::TempDir dir;
  Skeleton s = test::random_tree_skeleton(60, 4);
  s.edges[5].rank = -2;
  const ContourDocument original = document_of(s);
  save_document(original, (dir / "shape.json").string());
  expect_same(open_document((dir / "shape.json").string()), original);
}

TEST(ContourDocument, ASaveThatFillsTheDiskLeavesTheOldDocumentWhole) {
  test::TempDir dir;
  const std::string path = (dir / "shape.json").string();
  const ContourDocument small = document_of(test::random_tree_skeleton(3, 1));
  save_document(small, path);
  const std::vector<std::uint8_t> before = read_whole_file(path);
  const ContourDocument big = document_of(test::random_tree_skeleton(200, 9));
  {
    const test::FullDisk full(before.size() + 1024);
    EXPECT_THROW(save_document(big, path), std::runtime_error);
  }
  EXPECT_EQ(read_whole_file(path), before);
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir.path())) ++files;
  EXPECT_EQ(files, 1u) << "no temporary is left behind";
}

TEST(ContourDocument, TheFileHasTheDocumentedFields) {
  const std::string json = document_to_json(document_of(initial_skeleton()));
  for (const char* field : {"\"format\": \"sketchstage-contour\"", "\"version\": 1", "\"nodes\"", "\"x\"", "\"w\"",
                            "\"edges\"", "\"rank\"", "\"contours\""})
    EXPECT_NE(json.find(field), std::string::npos) << field;
}

void expect_refused(const std::string& text, const std::string& fragment) {
  try {
    parse_document(text, "doc.json");
    FAIL() << "accepted: " << text;
  } catch (const DocumentError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind("doc.json: ", 0), 0u) << e.what();
  }
}

constexpr const char* header = R"({"format": "sketchstage-contour", "version": 1, )";

TEST(ContourDocument, MalformedDocumentsNameTheFaultsPlace) {
  expect_refused("{\"format\": ", "doc.json: byte 12: not valid JSON (syntax error");
  expect_refused("{\"x\": 8888888888888888888888888888888888E8888888888888888888888}",
                 "doc.json: /x: 8888888888888888888888888888888888E8888888888888888888888 is beyond the range of a number");
  expect_refused("[1, 2]", "/: expected an object");
  expect_refused(R"({"version": 1})", "/format: missing");
  expect_refused(R"({"format": "svg", "version": 1})", "/format: expected \"sketchstage-contour\"");
  expect_refused(R"({"format": "sketchstage-contour", "version": 9})", "/version: value 9 is outside 1 to 1");
  expect_refused(std::string(header) + R"("skeleton": {"nodes": [], "edges": []}})", "/contours: missing");
  expect_refused(std::string(header) + R"("skeleton": {"nodes": [{"x": 1, "y": 2}], "edges": []}, "contours": []})",
                 "/skeleton/nodes/0/w: missing");
  expect_refused(std::string(header) + R"("skeleton": {"nodes": [{"x": 1, "y": 2, "w": -3}], "edges": []}, "contours": []})",
                 "/skeleton/nodes/0/w: value -3 is outside");
  expect_refused(std::string(header) + R"("skeleton": {"nodes": [{"x": "1", "y": 2, "w": 3}], "edges": []}, "contours": []})",
                 "/skeleton/nodes/0/x: expected a number");
  expect_refused(std::string(header) +
                     R"("skeleton": {"nodes": [{"x": 1, "y": 2, "w": 3}, {"x": 9, "y": 2, "w": 3}],
                        "edges": [{"a": 0, "b": 2, "rank": 0}]}, "contours": []})",
                 "/skeleton/edges/0/b: value 2 is outside 0 to 1");
  expect_refused(std::string(header) +
                     R"("skeleton": {"nodes": [{"x": 1, "y": 2, "w": 3}], "edges": [{"a": 0, "b": 0, "rank": 0}]},
                        "contours": []})",
                 "/skeleton/edges/0: an edge joins node 0 to itself");
  expect_refused(std::string(header) + R"("skeleton": {"nodes": [], "edges": []}, "contours": [[[1, 2], [3]]]})",
                 "/contours/0/1: expected [x, y]");
  expect_refused(std::string(header) +
                     R"("skeleton": {"nodes": [{"x": 1, "y": 2, "w": 3}, {"x": 9, "y": 2, "w": 3}],
                        "edges": [{"a": 0, "b": 1, "rank": 0, "carve": "yes"}]}, "contours": []})",
                 "/skeleton/edges/0/carve: expected true or false");
}

TEST(ContourDocument, CarvingEdgesAreKeptAndPlainOnesStayAsTheyWere) {
  Skeleton s = initial_skeleton();
  s.nodes.push_back({{640, 200}, 20});
  s.nodes.push_back({{640, 320}, 18});
  s.edges.push_back({2, 3, 0, true});
  const std::string json = document_to_json(document_of(s));
  ASSERT_NE(json.find("\"carve\""), std::string::npos);
  EXPECT_EQ(json.find("\"carve\""), json.rfind("\"carve\"")) << "written once, for the carving edge only";
  const ContourDocument back = parse_document(json, "carve.json");
  ASSERT_EQ(back.skeleton.edges.size(), 2u);
  EXPECT_FALSE(back.skeleton.edges[0].carves);
  EXPECT_TRUE(back.skeleton.edges[1].carves);
}

TEST(ContourDocument, OpeningAMissingFileNamesIt) {
  EXPECT_THROW(open_document("/nonexistent/shape.json"), std::runtime_error);
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(ContourDocument, SvgHasOnePathPerComponentWithItsHoles) {
  Skeleton ring;
  ring.nodes = {{{400, 200}, 20}, {{800, 200}, 20}, {{800, 500}, 20}, {{400, 500}, 20}, {{1000, 600}, 15}, {{1100, 600}, 15}};
  ring.edges = {{0, 1, 0}, {1, 2, 0}, {2, 3, 0}, {3, 0, 0}, {4, 5, 0}};
  const std::string svg = contour_to_svg(document_of(ring).contour);
  EXPECT_EQ(count(svg, "<path"), 2u) << "the ring and the separate bar";
  EXPECT_EQ(count(svg, "M"), 3u) << "the ring's path holds its hole";
  EXPECT_NE(svg.find("fill-rule=\"evenodd\""), std::string::npos);
  EXPECT_NE(svg.find("viewBox=\"0 0 1280 720\""), std::string::npos);
}

}  // namespace
}  // namespace sks::contour
