#include "geometry/part_containment.h"

#include "geometry/surface_samples.h"

namespace cogform {

PartContainmentCheck CheckPartContainment(const MechanismTemplate& t, const TargetShape& shape,
                                          const ShapeSegmentation& seg, const Design& d) {
  PartContainmentCheck check;
  for (size_t i = 0; i < t.components.size(); ++i) {
    const auto& c = t.components[i];
    int part = seg.PartOfComponent(static_cast<int>(i));
    if (part < 0 && !c.is_inside) continue;
    PartContainment pc;
    pc.component = c.id;
    pc.part = seg.PartName(part);
    double r, h;
    ProxyDimensions(c.kind, d.parts[i].s, &r, &h);
    for (const auto& sc : MakeSamples(c.kind, 2 * h, r, 3)) {
      double p[3], rho;
      SampleWorld(c.kind, sc, d.parts[i].x, d.parts[i].d, d.parts[i].s, p, &rho);
      Eigen::Vector3d q(p[0], p[1], p[2]);
      ++pc.samples;
      if (!shape.exact->IsInside(q)) {
        ++pc.outside_shape;
        continue;
      }
      int at = seg.PartAt(*shape.exact, q);
      if (at != part) {
        if (pc.in_other_part++ == 0) pc.other_part = seg.PartName(at);
      }
    }
    if (!pc.is_ok() && check.message.empty()) {
      check.message = c.id + " belongs to " + pc.part + " but ";
      if (pc.outside_shape)
        check.message += std::to_string(pc.outside_shape) + " of its " + std::to_string(pc.samples) + " samples lie outside the shape";
      else
        check.message += std::to_string(pc.in_other_part) + " of its " + std::to_string(pc.samples) + " samples lie in " + pc.other_part;
    }
    check.is_ok = check.is_ok && pc.is_ok();
    check.components.push_back(pc);
  }
  return check;
}

}  // namespace cogform
