// A cost function for terms made of one hinge per sample (collision, containment). Ceres'
// AutoDiffCostFunction would differentiate every sample on every evaluation; here each sample is
// first evaluated on doubles and only the active ones (hinge non-zero) are differentiated, with
// Jets. Inactive hinges are exactly 0 with a zero derivative, so the result is the same, at a
// fraction of the cost: most samples of most pairs are clear.
//
// Functor requirements: static constexpr int kBlockSizes[] (the parameter block sizes),
// kNumBlocks, kParameters (their sum); int num_residuals() const; and
//   template <typename T> T Residual(int i, T const* const* blocks) const.
#pragma once

#include <ceres/cost_function.h>
#include <ceres/jet.h>

#include <array>
#include <memory>

namespace cogform {

template <typename Functor>
class SampleHingeCost : public ceres::CostFunction {
 public:
  explicit SampleHingeCost(std::unique_ptr<Functor> f) : f_(std::move(f)) {
    for (int b = 0; b < Functor::kNumBlocks; ++b) mutable_parameter_block_sizes()->push_back(Functor::kBlockSizes[b]);
    set_num_residuals(f_->num_residuals());
  }
  const Functor& functor() const { return *f_; }

  bool Evaluate(double const* const* params, double* residuals, double** jacobians) const override {
    using Jet = ceres::Jet<double, Functor::kParameters>;
    const int m = num_residuals();
    if (jacobians)
      for (int b = 0; b < Functor::kNumBlocks; ++b)
        if (jacobians[b]) std::fill(jacobians[b], jacobians[b] + m * Functor::kBlockSizes[b], 0.0);
    std::array<Jet, Functor::kParameters> jet_storage;
    std::array<const Jet*, Functor::kNumBlocks> jet_blocks;
    bool jets_ready = false;
    for (int i = 0; i < m; ++i) {
      double v = f_->template Residual<double>(i, params);
      if (!std::isfinite(v)) return false;
      residuals[i] = v;
      if (!jacobians || v == 0.0) continue;
      if (!jets_ready) {
        int offset = 0;
        for (int b = 0; b < Functor::kNumBlocks; ++b) {
          for (int k = 0; k < Functor::kBlockSizes[b]; ++k) jet_storage[offset + k] = Jet(params[b][k], offset + k);
          jet_blocks[b] = &jet_storage[offset];
          offset += Functor::kBlockSizes[b];
        }
        jets_ready = true;
      }
      Jet r = f_->template Residual<Jet>(i, jet_blocks.data());
      int offset = 0;
      for (int b = 0; b < Functor::kNumBlocks; ++b) {
        if (jacobians[b])
          for (int k = 0; k < Functor::kBlockSizes[b]; ++k) jacobians[b][i * Functor::kBlockSizes[b] + k] = r.v[offset + k];
        offset += Functor::kBlockSizes[b];
      }
    }
    return true;
  }

 private:
  std::unique_ptr<Functor> f_;
};

}  // namespace cogform
