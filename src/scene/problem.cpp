#include "scene/problem.h"

namespace htamp::scene {

namespace {
// The first item named `name` in a (const or mutable) vector, or nullptr.
template <typename Items>
auto find_named(Items& items, const std::string& name) -> decltype(&items.front()) {
  for (auto& item : items)
    if (item.name == name) return &item;
  return nullptr;
}
}  // namespace

const MovableObject* Problem::find_movable(const std::string& n) const { return find_named(movable, n); }
MovableObject* Problem::find_movable(const std::string& n) { return find_named(movable, n); }
const FixedObject* Problem::find_fixed(const std::string& n) const { return find_named(fixed, n); }
const Region* Problem::find_region(const std::string& n) const { return find_named(regions, n); }

const GraspPolicy& Problem::grasp_policy(const MovableObject& object) const {
  return object.grasps ? *object.grasps : grasps;
}

std::string Literal::to_string() const {
  std::string s = "(";
  s += predicate_name(predicate);
  for (const std::string& a : args) s += " " + a;
  s += ")";
  return negated ? "(not " + s + ")" : s;
}

const char* shape_kind_name(ShapeKind kind) { return kind == ShapeKind::Box ? "box" : "cylinder"; }

const char* fixed_kind_name(FixedKind kind) {
  switch (kind) {
    case FixedKind::Box: return "box";
    case FixedKind::Tray: return "tray";
    case FixedKind::Shelf: return "shelf";
  }
  return "?";
}

const char* predicate_name(Literal::Predicate p) {
  switch (p) {
    case Literal::Predicate::OnRegion: return "on-region";
    case Literal::Predicate::InRegion: return "in-region";
    case Literal::Predicate::On: return "on";
    case Literal::Predicate::Holding: return "holding";
  }
  return "?";
}

}  // namespace htamp::scene
