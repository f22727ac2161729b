// The containment over a motion asks Embree only where a sample could still be the worst; what it
// reports must be what checking every pose in full reports.
#include <gtest/gtest.h>

#include <cmath>

#include "geometry/containment_check.h"
#include "io/template_json.h"
#include "io/file_cache.h"
#include "io/shape_file.h"
#include "model/mechanism_template.h"

namespace cogform {
namespace {

TEST(ContainmentOverMotion, ReportsWhatCheckingEveryPoseReportsWithFewerExactDistances) {
  auto t = LoadTemplate(std::string(COGFORM_SOURCE_DIR) + "/templates/drivetrain.json");
  ASSERT_TRUE(t.ok()) << t.error().message;
  ShapeOptions o;
  o.grid.store = std::make_shared<FileSdfStore>(COGFORM_TEST_GRID_CACHE);
  auto shape = LoadTargetShape(std::string(COGFORM_SOURCE_DIR) + "/assets/car.obj", o, Eigen::Vector3d(2, 1, 1));
  ASSERT_TRUE(shape.ok()) << shape.error().message;
  const Design rest = Design::FromTemplate(*t);
  std::vector<int> parts;
  for (size_t i = 0; i < t->components.size(); ++i)
    if (t->components[i].is_inside) parts.push_back(static_cast<int>(i));
  ASSERT_GT(parts.size(), 4u);
  // The whole mechanism carried along a loop through the car and out of it (so the worst moves
  // from part to part), each part also turned a little about the vertical.
  ContainmentOverMotion over(*t, **shape, rest, parts);
  double full_worst = 1e300;
  int full_pose = -1, over_pose = -1, samples_per_pose = 0;
  std::string full_part;
  const int poses = 240;
  for (int s = 0; s < poses; ++s) {
    const double a = 2 * M_PI * s / poses;
    Design posed = rest;
    for (int i : parts) {
      posed.parts[i].x[0] += 45 * std::sin(a);
      posed.parts[i].x[1] += 6 * std::sin(3 * a);
      posed.parts[i].x[2] += 8 * std::cos(2 * a);
      const double c = std::cos(0.3 * std::sin(a)), n = std::sin(0.3 * std::sin(a));
      const double dx = posed.parts[i].d[0], dy = posed.parts[i].d[1];
      posed.parts[i].d[0] = c * dx - n * dy, posed.parts[i].d[1] = n * dx + c * dy;
    }
    ContainmentCheck full = CheckContainment(*t, **shape, posed, &parts);
    if (full.min_margin_mm < full_worst) full_worst = full.min_margin_mm, full_pose = s, full_part = full.worst_component;
    if (over.Check(posed)) over_pose = s;
    if (s == 0) samples_per_pose = over.exact_queries();
  }
  EXPECT_DOUBLE_EQ(over.min_margin_mm(), full_worst);
  EXPECT_EQ(over_pose, full_pose);
  EXPECT_EQ(over.worst_component(), full_part);
  EXPECT_LT(full_worst, 0) << "the loop was meant to carry a part out of the car";
  // The first pose asks every sample; the others only the few near the worst.
  EXPECT_GT(samples_per_pose, 50);
  EXPECT_LT(over.exact_queries(), poses * samples_per_pose / 4);
}

}  // namespace
}  // namespace cogform
