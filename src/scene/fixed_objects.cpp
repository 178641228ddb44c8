#include "scene/fixed_objects.h"

#include <string>

namespace htamp::scene {

namespace {

BoxPart make_part(std::string name, const Eigen::Vector3d& center, const Eigen::Vector3d& size) {
  BoxPart part;
  part.name = std::move(name);
  part.pose = Pose::Identity();
  part.pose.translation() = center;
  part.size = size;
  return part;
}

// A region on a horizontal surface of `object` at object-frame centre `center` (z = surface height).
Region make_surface_region(const FixedObject& object, const std::string& name, const Eigen::Vector3d& center,
                           const Eigen::Vector2d& size) {
  Region region;
  region.name = name;
  region.support = object.name;
  region.pose = object.pose * Eigen::Translation3d(center);
  region.size = size;
  region.generated = true;
  region.where = object.where;
  return region;
}

void expand_tray(FixedObject& o, std::vector<Region>& regions) {
  const TrayParams& p = o.tray;
  const double sx = o.size.x(), sy = o.size.y(), sz = o.size.z();
  const double bottom = -0.5 * sz;
  const double wall_z = bottom + p.floor_thickness + 0.5 * p.wall_height;
  const double wt = p.wall_thickness;
  o.parts.push_back(make_part("floor", {0, 0, bottom + 0.5 * p.floor_thickness}, {sx, sy, p.floor_thickness}));
  // The x walls span the full width; the y walls fit between them.
  o.parts.push_back(make_part("wall_back", {0.5 * sx - 0.5 * wt, 0, wall_z}, {wt, sy, p.wall_height}));
  o.parts.push_back(make_part("wall_front", {-0.5 * sx + 0.5 * wt, 0, wall_z}, {wt, sy, p.wall_height}));
  o.parts.push_back(make_part("wall_left", {0, 0.5 * sy - 0.5 * wt, wall_z}, {sx - 2 * wt, wt, p.wall_height}));
  o.parts.push_back(make_part("wall_right", {0, -0.5 * sy + 0.5 * wt, wall_z}, {sx - 2 * wt, wt, p.wall_height}));
  Region surface = make_surface_region(o, p.region.empty() ? o.name : p.region,
                                       {0, 0, bottom + p.floor_thickness}, {sx - 2 * wt, sy - 2 * wt});
  surface.capacity = p.capacity;
  regions.push_back(surface);
}

double shelf_level_height(const FixedObject& o) {
  const int n = static_cast<int>(o.shelf.levels.size());
  return (o.size.z() - (n + 1) * o.shelf.board_thickness) / n;
}

void expand_shelf(FixedObject& o, std::vector<Region>& regions) {
  const double t = o.shelf.board_thickness;
  const double sx = o.size.x(), sy = o.size.y(), sz = o.size.z();
  const int n = static_cast<int>(o.shelf.levels.size());
  const double level_height = shelf_level_height(o);
  const double inner_x = sx - t;          // from the entrance (-x) to the back wall
  const double inner_y = sy - 2 * t;
  const double inner_cx = -0.5 * t;
  o.parts.push_back(make_part("back", {0.5 * sx - 0.5 * t, 0, 0}, {t, sy, sz}));
  o.parts.push_back(make_part("side_left", {inner_cx, 0.5 * sy - 0.5 * t, 0}, {inner_x, t, sz}));
  o.parts.push_back(make_part("side_right", {inner_cx, -0.5 * sy + 0.5 * t, 0}, {inner_x, t, sz}));
  // n + 1 horizontal boards: the floor, one between each pair of levels, and the top.
  for (int k = 0; k <= n; ++k) {
    const double z = -0.5 * sz + 0.5 * t + k * (level_height + t);
    const std::string name = k == 0 ? "board_bottom" : k == n ? "board_top" : "board_" + std::to_string(k);
    o.parts.push_back(make_part(name, {inner_cx, 0, z}, {inner_x, inner_y, t}));
  }
  for (int k = 0; k < n; ++k) {
    const double surface_z = -0.5 * sz + t + k * (level_height + t);
    Region level = make_surface_region(o, o.shelf.levels[k], {inner_cx, 0, surface_z}, {inner_x, inner_y});
    level.clearance = level_height;
    regions.push_back(level);
  }
}

}  // namespace

double tray_height(const TrayParams& tray) { return tray.floor_thickness + tray.wall_height; }

void validate_fixed_parameters(const FixedObject& o) {
  auto fail = [&](const std::string& what) {
    throw InputError(o.where, "fixed object '" + o.name + "': " + what);
  };
  if (!(o.size.x() > 0 && o.size.y() > 0 && o.size.z() > 0)) fail("size must be positive");
  if (o.kind == FixedKind::Tray) {
    const TrayParams& p = o.tray;
    if (!(p.floor_thickness > 0 && p.wall_thickness > 0 && p.wall_height > 0))
      fail("tray floor_thickness, wall_thickness and wall_height must be positive");
    if (!(o.size.x() > 2 * p.wall_thickness && o.size.y() > 2 * p.wall_thickness))
      fail("tray walls leave no room inside");
    if (p.capacity < -1) fail("tray capacity must be -1 (unlimited) or >= 0");
  } else if (o.kind == FixedKind::Shelf) {
    const ShelfParams& p = o.shelf;
    if (p.levels.empty()) fail("a shelf needs at least one level");
    if (!(p.board_thickness > 0)) fail("shelf board_thickness must be positive");
    if (!(o.size.x() > p.board_thickness && o.size.y() > 2 * p.board_thickness))
      fail("shelf boards leave no room inside");
    if (!(shelf_level_height(o) > 0)) fail("shelf is too low for its number of levels");
  }
}

void expand_fixed_object(FixedObject& o, std::vector<Region>& regions) {
  validate_fixed_parameters(o);
  o.parts.clear();
  switch (o.kind) {
    case FixedKind::Box: o.parts.push_back(make_part("body", Eigen::Vector3d::Zero(), o.size)); break;
    case FixedKind::Tray: expand_tray(o, regions); break;
    case FixedKind::Shelf: expand_shelf(o, regions); break;
  }
}

}  // namespace htamp::scene
