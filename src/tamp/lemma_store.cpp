#include "tamp/lemma_store.h"

#include <algorithm>

namespace htamp::tamp {

uint64_t LemmaStore::placement_key(const reasoning::WorldView& world) {
  reasoning::WorldView w = world;
  w.arm[0] = w.arm[1] = reasoning::ArmConfig::Zero();
  return w.key();
}

void LemmaStore::learn(uint64_t placement, task::FactId fact) {
  std::vector<task::FactId>& v = facts_[placement];
  if (std::find(v.begin(), v.end(), fact) != v.end()) return;
  v.push_back(fact);
  ++count_;
}

const std::vector<task::FactId>& LemmaStore::facts(uint64_t placement) const {
  static const std::vector<task::FactId> kNone;
  auto it = facts_.find(placement);
  return it == facts_.end() ? kNone : it->second;
}

}  // namespace htamp::tamp
