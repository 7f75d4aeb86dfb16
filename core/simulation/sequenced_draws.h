#pragma once
// Random vectors and rotations drawn in one fixed order on every compiler.
//
// The arguments of a call such as Vector3d(g(rng), g(rng), g(rng)) are evaluated in an
// unspecified order (GCC draws the last one first, Clang the first one first), so one seed gave
// different simulated data per compiler: the ASan tree (Clang) saw other data than the release
// tree (GCC). These helpers draw z, then y, then x (and w last for a quaternion): the order GCC
// used, so every figure measured on the simulator before stays the same.
#include <Eigen/Geometry>

namespace magcal::sim {

// draw() returns one random number; it is called three times, for z, y, x in that order.
template <class Draw>
Eigen::Vector3d drawVector3(Draw&& draw) {
  const double z = draw();
  const double y = draw();
  const double x = draw();
  return {x, y, z};
}

// Four draws, for z, y, x, w in that order (a normalised 4-D Gaussian is a uniform rotation).
template <class Draw>
Eigen::Quaterniond drawQuaternion(Draw&& draw) {
  const double z = draw();
  const double y = draw();
  const double x = draw();
  const double w = draw();
  return Eigen::Quaterniond(w, x, y, z);
}

}  // namespace magcal::sim
