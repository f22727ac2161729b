// Reading segmentations: cutting planes or face labels, and a plain error with its JSON path
// (or file and line) for each kind of bad input.
#include "io/segmentation_json.h"

#include <gtest/gtest.h>

#include <fstream>

#include "io/template_json.h"
#include "support/shapes.h"
#include "support/scratch.h"

namespace cogform {
namespace {

std::string Temp(const std::string& name) { return testing::ScratchPath("seg_" + name); }

void Write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

class SegmentationJson : public ::testing::Test {
 protected:
  void SetUp() override {
    auto loaded = LoadTemplate(std::string(COGFORM_SOURCE_DIR) + "/tests/data/slider_crank.json");
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    t = *loaded;
    ShapeOptions o;
    o.yaw_deg = 0;
    auto s = PrepareTargetShape(testing::MakeSphere(50, 3), "sphere", o, {1, 1, 1});
    ASSERT_TRUE(s.ok()) << s.error().message;
    shape = std::move(*s);
  }
  Result<ShapeSegmentation> Load(const std::string& text) {
    Write(Temp("s.json"), text);
    return LoadSegmentation(Temp("s.json"), t, *shape);
  }
  std::string ErrorOf(const std::string& text) {
    auto s = Load(text);
    EXPECT_FALSE(s.ok());
    return s.ok() ? "" : s.error().message;
  }
  MechanismTemplate t;
  std::unique_ptr<TargetShape> shape;
};

const char* kCap = R"({"parts": [{"name": "cap", "handles": ["hand"], "components": ["slider"],
  "planes": [{"point": [0, 0, 80], "normal": [0, 0, 2]}]}]})";

TEST_F(SegmentationJson, PlanesLabelTheFacesBeyondThem) {
  auto s = Load(kCap);
  ASSERT_TRUE(s.ok()) << s.error().message;
  ASSERT_EQ(s->parts.size(), 1u);
  EXPECT_EQ(s->parts[0].name, "cap");
  EXPECT_EQ(s->parts[0].handles, std::vector<int>{t.IndexOf("hand")});
  EXPECT_EQ(s->parts[0].components, std::vector<int>{t.IndexOf("slider")});
  EXPECT_NEAR(s->parts[0].planes[0].normal.z(), 1, 1e-12);  // normalised
  EXPECT_GT(s->parts[0].faces, 0);
  EXPECT_LT(s->parts[0].faces, static_cast<int>(shape->mesh.triangles.size()) / 2);
  EXPECT_EQ(s->PartOfComponent(t.IndexOf("hand")), 0);
  EXPECT_EQ(s->PartOfComponent(t.IndexOf("guide")), -1);
  EXPECT_EQ(s->PartAt(*shape->exact, {0, 0, 95}), 0);
  EXPECT_EQ(s->PartAt(*shape->exact, {0, 0, 20}), -1);
}

TEST_F(SegmentationJson, FaceLabelsFromAFileBesideIt) {
  std::string labels = "# one line per triangle\n";
  size_t n = shape->mesh.triangles.size();
  for (size_t f = 0; f < n; ++f) labels += f < 5 ? "cap\n" : "body\n";
  Write(Temp("labels.txt"), labels);
  auto s = Load(R"({"parts": [{"name": "cap", "handles": ["hand"]}], "face_labels": "seg_labels.txt"})");
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_EQ(s->parts[0].faces, 5);
  EXPECT_EQ(s->face_part[4], 0);
  EXPECT_EQ(s->face_part[5], -1);

  Write(Temp("labels.txt"), "cap\nbody\n");
  EXPECT_NE(ErrorOf(R"({"parts": [{"name": "cap", "handles": ["hand"]}], "face_labels": "seg_labels.txt"})")
                .find("2 labels for a shape of " + std::to_string(n) + " triangles"),
            std::string::npos);
  Write(Temp("labels.txt"), "cap\n\nbody\nleg\n");
  EXPECT_NE(ErrorOf(R"({"parts": [{"name": "cap", "handles": ["hand"]}], "face_labels": "seg_labels.txt"})")
                .find("seg_labels.txt:4: 'leg' is not a part of the segmentation"),
            std::string::npos);
}

// A part given by labels gets the plane of its border for the solver when the border is one
// planar loop (the sphere's cap above z = 80: a circle there, the normal up); two caps far apart
// labelled as one part have no such plane and are only checked.
TEST_F(SegmentationJson, LabelledPartsGetTheirBorderPlaneWhenItIsOne) {
  auto labels_where = [&](auto in_part) {
    std::string text;
    for (const auto& f : shape->mesh.triangles) {
      Eigen::Vector3d c = (shape->mesh.vertices[f[0]] + shape->mesh.vertices[f[1]] + shape->mesh.vertices[f[2]]) / 3;
      text += in_part(c) ? "cap\n" : "body\n";
    }
    Write(Temp("labels.txt"), text);
    return Load(R"({"parts": [{"name": "cap", "handles": ["hand"]}], "face_labels": "seg_labels.txt"})");
  };
  Box3 box = BoundingBox(shape->mesh);
  double top = box.max.z() - 0.2 * box.size().z(), bottom = box.min.z() + 0.2 * box.size().z();
  auto cap = labels_where([&](const Eigen::Vector3d& c) { return c.z() > top; });
  ASSERT_TRUE(cap.ok()) << cap.error().message;
  ASSERT_TRUE(cap->parts[0].border_plane.has_value());
  EXPECT_GT(cap->parts[0].border_plane->normal.z(), 0.999);
  EXPECT_NEAR(cap->parts[0].border_plane->point.z(), top, 0.05 * box.size().z());
  ASSERT_EQ(cap->parts[0].SolverPlanes().size(), 1u);
  auto two = labels_where([&](const Eigen::Vector3d& c) { return c.z() > top || c.z() < bottom; });
  ASSERT_TRUE(two.ok()) << two.error().message;
  EXPECT_FALSE(two->parts[0].border_plane.has_value());
  EXPECT_TRUE(two->parts[0].SolverPlanes().empty());
}

TEST_F(SegmentationJson, BadInputNamesWhatAndWhere) {
  struct Case {
    std::string text, expected;
  } cases[] = {
      {R"([1, 2])", "parts: a segmentation is an object"},
      {R"({"parts": [{"name": "body", "handles": ["hand"], "planes": [{"point": [0,0,80], "normal": [0,0,1]}]}]})",
       "parts[0].name: a moving part needs a name other than \"body\""},
      {R"({"parts": [{"name": "cap", "handles": ["hand"], "planes": [{"point": [0,0,80], "normal": [0,0,1]}]},
                     {"name": "cap", "handles": ["hand"], "planes": [{"point": [0,0,80], "normal": [0,0,1]}]}]})",
       "parts[1].name: 'cap' names two parts"},
      {R"({"parts": [{"name": "cap", "handles": ["nope"], "planes": [{"point": [0,0,80], "normal": [0,0,1]}]}]})",
       "parts[0].handles[0]: no component 'nope'"},
      {R"({"parts": [{"name": "cap", "handles": ["guide"], "planes": [{"point": [0,0,80], "normal": [0,0,1]}]}]})",
       "parts[0].handles[0]: 'guide' is not a handle"},
      {R"({"parts": [{"name": "cap", "handles": ["hand"], "components": ["hand"], "planes": [{"point": [0,0,80], "normal": [0,0,1]}]}]})",
       "parts[0].components[0]: 'hand' already belongs to another part"},
      {R"({"parts": [{"name": "cap", "handles": [], "planes": [{"point": [0,0,80], "normal": [0,0,1]}]}]})",
       "parts[0].handles: a moving part must be held by at least one handle"},
      {R"({"parts": [{"name": "cap", "handles": ["hand"]}]})", "parts[0].planes: give the part's cutting planes"},
      {R"({"parts": [{"name": "cap", "handles": ["hand"], "planes": [{"point": [0,0,80], "normal": [0,0,0]}]}]})",
       "parts[0].planes[0].normal: must not be zero"},
      {R"({"parts": [{"name": "cap", "handles": ["hand"], "planes": [{"point": [0,0], "normal": [0,0,1]}]}]})",
       "parts[0].planes[0].point"},
      {R"({"parts": [{"name": "cap", "handles": ["hand"], "planes": [{"point": [0,0,200], "normal": [0,0,1]}]}]})",
       "parts[0]: 'cap' has no faces of the shape"},
  };
  for (const auto& c : cases) {
    std::string e = ErrorOf(c.text);
    EXPECT_NE(e.find(Temp("s.json") + ": "), std::string::npos) << e;
    EXPECT_NE(e.find(c.expected), std::string::npos) << "expected '" << c.expected << "' in: " << e;
  }
  EXPECT_NE(ErrorOf("{\"parts\": [\n  {\"name\": }\n]}").find(":2:"), std::string::npos);  // file:line:column
}

}  // namespace
}  // namespace cogform
