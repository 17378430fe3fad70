#include "hmd_sim/env.h"

#include <stdexcept>

namespace hmd_sim {

void requireFiniteVector(const Eigen::VectorXd& value, int size, const std::string& field) {
  if (value.size() != size) {
    throw std::invalid_argument(field + ": expected " + std::to_string(size) + " values, got " +
                                std::to_string(value.size()));
  }
  for (int i = 0; i < value.size(); ++i) {
    if (!std::isfinite(value[i])) {
      throw std::invalid_argument(field + ": entry " + std::to_string(i) + " is not finite");
    }
  }
}

}  // namespace hmd_sim
