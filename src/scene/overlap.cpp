#include "scene/overlap.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace htamp::scene {

namespace {

Eigen::Matrix2d rotation(double yaw) {
  Eigen::Matrix2d r;
  r << std::cos(yaw), -std::sin(yaw), std::sin(yaw), std::cos(yaw);
  return r;
}

std::array<Eigen::Vector2d, 4> corners(const UprightSolid& s) {
  const Eigen::Matrix2d r = rotation(s.yaw);
  std::array<Eigen::Vector2d, 4> c;
  int i = 0;
  for (double sx : {-1.0, 1.0})
    for (double sy : {-1.0, 1.0}) c[i++] = s.center + r * Eigen::Vector2d(sx * s.half.x(), sy * s.half.y());
  return c;
}

// Separating-axis test for two rectangles: they overlap by more than tol on all four candidate axes.
bool rects_overlap(const UprightSolid& a, const UprightSolid& b, double tol) {
  const auto ca = corners(a), cb = corners(b);
  for (const UprightSolid* s : {&a, &b}) {
    const Eigen::Matrix2d r = rotation(s->yaw);
    for (int k = 0; k < 2; ++k) {
      const Eigen::Vector2d axis = r.col(k);
      double amin = 1e300, amax = -1e300, bmin = 1e300, bmax = -1e300;
      for (const auto& p : ca) { amin = std::min(amin, axis.dot(p)); amax = std::max(amax, axis.dot(p)); }
      for (const auto& p : cb) { bmin = std::min(bmin, axis.dot(p)); bmax = std::max(bmax, axis.dot(p)); }
      if (std::min(amax, bmax) - std::max(amin, bmin) <= tol) return false;
    }
  }
  return true;
}

bool rect_disc_overlap(const UprightSolid& rect, const UprightSolid& disc, double tol) {
  const Eigen::Vector2d local = rotation(rect.yaw).transpose() * (disc.center - rect.center);
  const Eigen::Vector2d closest(std::clamp(local.x(), -rect.half.x(), rect.half.x()),
                                std::clamp(local.y(), -rect.half.y(), rect.half.y()));
  // A disc centre inside the rectangle always overlaps.
  if (closest == local) return true;
  return (local - closest).norm() < disc.radius - tol;
}

}  // namespace

double yaw_of(const Pose& p) { return std::atan2(p.linear()(1, 0), p.linear()(0, 0)); }

bool is_upright(const Pose& p, double tolerance) {
  return std::acos(std::clamp(p.linear()(2, 2), -1.0, 1.0)) <= tolerance;
}

UprightSolid solid_at(const MovableObject& o, const Pose& w) {
  UprightSolid s;
  s.disc = o.shape == ShapeKind::Cylinder;
  s.center = w.translation().head<2>();
  s.yaw = yaw_of(w);
  s.half = 0.5 * o.size.head<2>();
  s.radius = o.radius();
  s.z_min = w.translation().z() - 0.5 * o.height();
  s.z_max = w.translation().z() + 0.5 * o.height();
  return s;
}

UprightSolid solid_of(const MovableObject& o) { return solid_at(o, o.pose); }

UprightSolid solid_of(const FixedObject& o, const BoxPart& part) {
  const Pose w = o.pose * part.pose;
  UprightSolid s;
  s.center = w.translation().head<2>();
  s.yaw = yaw_of(w);
  s.half = 0.5 * part.size.head<2>();
  s.z_min = w.translation().z() - 0.5 * part.size.z();
  s.z_max = w.translation().z() + 0.5 * part.size.z();
  return s;
}

bool footprints_overlap(const UprightSolid& a, const UprightSolid& b, double tol) {
  if (a.disc && b.disc) return (a.center - b.center).norm() < a.radius + b.radius - tol;
  if (a.disc) return rect_disc_overlap(b, a, tol);
  if (b.disc) return rect_disc_overlap(a, b, tol);
  return rects_overlap(a, b, tol);
}

bool solids_overlap(const UprightSolid& a, const UprightSolid& b, double tol) {
  if (std::min(a.z_max, b.z_max) - std::max(a.z_min, b.z_min) <= tol) return false;
  return footprints_overlap(a, b, tol);
}

bool point_inside(const Eigen::Vector2d& xy, const Pose& w, const Eigen::Vector2d& size, double tol) {
  const Eigen::Vector2d local = rotation(yaw_of(w)).transpose() * (xy - w.translation().head<2>());
  return std::abs(local.x()) <= 0.5 * size.x() + tol && std::abs(local.y()) <= 0.5 * size.y() + tol;
}

bool footprint_inside(const UprightSolid& s, const Pose& w, const Eigen::Vector2d& size, double tol) {
  if (s.disc) {
    const Eigen::Vector2d local = rotation(yaw_of(w)).transpose() * (s.center - w.translation().head<2>());
    return std::abs(local.x()) + s.radius <= 0.5 * size.x() + tol &&
           std::abs(local.y()) + s.radius <= 0.5 * size.y() + tol;
  }
  for (const Eigen::Vector2d& c : corners(s))
    if (!point_inside(c, w, size, tol)) return false;
  return true;
}

}  // namespace htamp::scene
