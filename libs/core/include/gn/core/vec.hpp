// Small fixed-size linear algebra types (Eigen), used outside the hot loops.
#pragma once

#include <Eigen/Core>

namespace gn {

using Vec2 = Eigen::Vector2d;
using Mat2 = Eigen::Matrix2d;

}  // namespace gn
