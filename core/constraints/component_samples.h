#pragma once
#include <vector>

#include "geometry/surface_samples.h"
#include "model/component_kind.h"
#include "util/scalar.h"

namespace cogform {

// The sample balls of one component, shared by the SampleHingeCost functors that put one hinge
// on each of them (containment in the shape, keeping to one side of a part's cut).
// blocks: x (3), d (3), s (4)
struct ComponentSamples {
  static constexpr int kNumBlocks = 3;
  static constexpr int kBlockSizes[kNumBlocks] = {3, 3, 4};
  static constexpr int kParameters = 10;

  ComponentKind kind;
  std::vector<SampleCoefficients> samples;

  int num_residuals() const { return static_cast<int>(samples.size()); }
  // Sample i's centre p (world, mm) and ball radius rho at the blocks.
  template <typename T>
  void World(int i, T const* const* b, T* p, T* rho) const {
    SampleWorld(kind, samples[i], b[0], b[1], b[2], p, rho);
  }
};

// sqrt(lambda) * max(excess, 0): the soft hinge of containment-like energies.
template <typename T>
T WeightedExcess(const T& excess, double sqrt_weight) {
  return ScalarOf(excess) > 0 ? excess * sqrt_weight : T(0) * excess;
}

}  // namespace cogform
