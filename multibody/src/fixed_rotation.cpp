#include "pemo/multibody/fixed_rotation.hpp"

namespace pemo::multibody {

FixedRotation::FixedRotation(const Eigen::Matrix3d& r) : r_(r) {
  // A signed permutation has exactly one nonzero (±1) per row; a rotation then has one per
  // column too. Entries are compared exactly: a near-permutation (an rpy of 1.5707963) is a
  // different rotation and keeps the general product.
  permutation_ = true;
  for (int i = 0; i < 3 && permutation_; ++i) {
    int nonzero = 0;
    for (int j = 0; j < 3; ++j) {
      const double v = r(i, j);
      if (v == 0.0) continue;
      if (v != 1.0 && v != -1.0) permutation_ = false;
      ++nonzero;
      pick_[i] = j;
      sign_[i] = v;
      pickT_[j] = i;
      signT_[j] = v;
    }
    if (nonzero != 1) permutation_ = false;
  }
  if (permutation_) {
    permutation_ = pick_[0] != pick_[1] && pick_[1] != pick_[2] && pick_[0] != pick_[2];
  }
}

}  // namespace pemo::multibody
