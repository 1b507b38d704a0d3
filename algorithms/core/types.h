// Geometric types shared by every family. Units are millimetres at every interface.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace castbench {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Points2 = std::vector<Vec2>;  // C++17 aligned new makes std::vector of fixed-size
using Points3 = std::vector<Vec3>;  // Eigen vectors safe without Eigen's aligned_allocator.
using Normals3 = std::vector<Vec3>;
using Isometry3 = Eigen::Isometry3d;  // named T_to_from: T_base_camera maps camera -> base

// True if every coordinate of every point is finite.
template <typename Points>
bool AllFinite(const Points& points) {
  for (const auto& p : points) {
    if (!p.allFinite()) return false;
  }
  return true;
}

}  // namespace castbench
