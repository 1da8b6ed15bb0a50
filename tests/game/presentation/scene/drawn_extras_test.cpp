#include "game/presentation/scene/drawn_extras.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "engine/gltf/gltf_error.hpp"
#include "game/presentation/scene/building_settings.hpp"
#include "systems/studio/initial_shape.hpp"

namespace sks::game {
namespace {

std::string error_of(const std::string& drawn) {
  try {
    read_building_settings(R"({"sketchstage": {"drawn": )" + drawn + "}}", "/nodes/3", "s.gltf");
  } catch (const gltf::GltfError& e) {
    return e.what();
  }
  return "";
}

const std::string oval_document = R"({"format": "sketchstage-contour", "version": 1, "skeleton": {"nodes": [{"x": 500, "y": 360, "w": 90},
    {"x": 780, "y": 360, "w": 90}], "edges": [{"a": 0, "b": 1, "rank": 0}]}, "contours": []})";

TEST(DrawnExtras, WhatIsWrittenReadsBackAsTheSameShape) {
  DrawnShape shape{false, 0.25, 42.0, contour::initial_skeleton(), {633.5, 362.25}};
  BuildingDeformation bent;
  bent.bend_angle_deg = 20.0;
  const std::string extras = drawn_building_extras(shape, 7, bent);
  const BuildingSettings read = read_building_settings(extras, "/nodes/0", "s.gltf");
  ASSERT_TRUE(read.drawn);
  EXPECT_FALSE(read.drawn->profile);
  EXPECT_EQ(read.drawn->metres_per_pixel, 0.25);
  EXPECT_EQ(read.drawn->height, 42.0);
  EXPECT_EQ(read.drawn->origin_pixel, shape.origin_pixel);
  ASSERT_EQ(read.drawn->skeleton.nodes.size(), shape.skeleton.nodes.size());
  EXPECT_EQ(read.drawn->skeleton.nodes[1].position, shape.skeleton.nodes[1].position);
  EXPECT_EQ(read.importance, 7);
  EXPECT_EQ(read.deformation, bent);
  EXPECT_EQ(read.role, NodeRole::building);
}

TEST(DrawnExtras, AFootprintWithoutAnOriginStandsOnItsCentroid) {
  const std::string drawn = R"({"kind": "footprint", "metres_per_pixel": 0.1, "height": 30, "document": )" + oval_document + "}";
  const BuildingSettings read = read_building_settings(R"({"sketchstage": {"drawn": )" + drawn + "}}", "/nodes/0", "s.gltf");
  ASSERT_TRUE(read.drawn);
  EXPECT_NEAR(read.drawn->origin_pixel.x, 640.0, 0.5) << "the oval is symmetric about its middle";
  EXPECT_NEAR(read.drawn->origin_pixel.y, 360.0, 0.5);
}

TEST(DrawnExtras, NamesTheFaultyValue) {
  EXPECT_EQ(error_of(R"({"metres_per_pixel": 0.1})"), "s.gltf: /nodes/3/extras/sketchstage/drawn/kind: missing");
  EXPECT_EQ(error_of(R"({"kind": "roof"})"), "s.gltf: /nodes/3/extras/sketchstage/drawn/kind: must be \"footprint\" or \"profile\"");
  EXPECT_EQ(error_of(R"({"kind": "profile", "metres_per_pixel": 0})"),
            "s.gltf: /nodes/3/extras/sketchstage/drawn/metres_per_pixel: value 0 is outside 1e-06 to 1e+06");
  EXPECT_EQ(error_of(R"({"kind": "footprint", "metres_per_pixel": 0.1})"), "s.gltf: /nodes/3/extras/sketchstage/drawn/height: missing");
  EXPECT_EQ(error_of(R"({"kind": "profile", "metres_per_pixel": 0.1, "origin_pixel": [1], "document": {}})"),
            "s.gltf: /nodes/3/extras/sketchstage/drawn/origin_pixel: expected 2 to 2 entries");
  EXPECT_EQ(error_of(R"({"kind": "profile", "metres_per_pixel": 0.1, "document": 3})"),
            "s.gltf: /nodes/3/extras/sketchstage/drawn/document: expected an object (a contour document)");
  const std::string bad_document = error_of(R"({"kind": "profile", "metres_per_pixel": 0.1, "document": {"format": "x"}})");
  EXPECT_EQ(bad_document.rfind("s.gltf: /nodes/3/extras/sketchstage/drawn/document: ", 0), 0u) << bad_document;
}

TEST(DrawnExtras, ANewShapeKeepsTheNodesOtherExtras) {
  DrawnShape shape{false, 0.125, 30.0, contour::initial_skeleton(), {640, 360}};
  const nlohmann::json extras = nlohmann::json::parse(
      with_drawn_shape(R"({"author": "ana", "sketchstage": {"importance": 9, "note": "keep"}})", shape));
  EXPECT_EQ(extras["author"], "ana");
  EXPECT_EQ(extras["sketchstage"]["importance"], 9);
  EXPECT_EQ(extras["sketchstage"]["note"], "keep");
  EXPECT_EQ(extras["sketchstage"]["drawn"]["kind"], "footprint");
  EXPECT_EQ(extras["sketchstage"]["drawn"]["document"]["skeleton"]["nodes"].size(), 2u);
}

}  // namespace
}  // namespace sks::game
