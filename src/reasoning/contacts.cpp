#include "reasoning/contacts.h"

namespace htamp::reasoning {

Contacts arm_contacts(scene::CollisionScene& scene, Arm arm, const ArmConfig& q, double opening, bool with_held,
                      const std::string& ignore) {
  scene.world.set_arm(arm, q, opening);
  const collision::CollisionReport report = scene.world.check_arm(arm, collision::QueryMode::AllObjects, with_held);
  Contacts c;
  c.hard = report.robot || !report.obstacles.empty();
  for (collision::ObjectId id : report.movable) {
    const std::string& name = scene.world.object_name(id);
    if (name != ignore) c.movable.insert(name);
  }
  return c;
}

}  // namespace htamp::reasoning
