#include "tamp/geometric_checker.h"

#include <cstdio>

namespace htamp::tamp {

using geometry::Arm;

GeometricChecker::GeometricChecker(HtampContext& context) : ctx_(context), alg1_(context) {}

task::RelaxedPlanCheck GeometricChecker::check(const task::State& s, const task::Evaluation& relaxed) {
  ++stats_.checks;
  if (ctx_.lemmas) {
    const WorldView w = ctx_.world_of(s, ctx_.geometry.decode(s));
    placement_ = LemmaStore::placement_key(w);
    // Learned with an arm away from home, a blocked grasp may be the other arm's doing: not kept.
    keep_ = w.arm[0].isApprox(reasoning::home_config(Arm::Left), 1e-9) &&
            w.arm[1].isApprox(reasoning::home_config(Arm::Right), 1e-9);
    task::RelaxedPlanCheck known;
    for (task::FactId f : ctx_.lemmas->facts(placement_))
      if (!s.test(f)) known.facts_to_add.push_back(f);
    if (!known.facts_to_add.empty()) {
      known.accepted = false;
      ++stats_.recalled;
      return known;
    }
  }
  for (int pass = 0;; ++pass) {
    bool resampled = false;
    task::RelaxedPlanCheck out = check_once(s, relaxed, pass < kResamplePasses, resampled);
    if (!resampled) return out;
  }
}

// The relaxed plan's actions see the state's geometry, except for the objects earlier actions carried.
struct GeometricChecker::Pass : RelaxedWalk {
  GeometricChecker& checker;
  bool& resampled;             // set when slots were sampled again: the caller checks again
  task::RelaxedPlanCheck out;  // the verdict being built

  Pass(GeometricChecker& c, const task::State& state, const DecodedState& decoded, bool resample_allowed,
       bool& resampled_flag)
      : RelaxedWalk(state, decoded, c.ctx_.world_of(state, decoded), c.ctx_.realized_of(state), resample_allowed),
        checker(c), resampled(resampled_flag) {}
  bool reject(const std::vector<std::optional<task::FactId>>& facts, Learned kind) override {
    return checker.reject(*this, facts, kind);
  }
  void resample(const std::vector<int>& misplaced) override { checker.resample(*this, misplaced); }
};

// Alg. 1 on each action of the relaxed plan, layer by layer; the first that learns facts or resamples a
// slot ends the walk.
task::RelaxedPlanCheck GeometricChecker::check_once(const task::State& s, const task::Evaluation& relaxed,
                                                    bool may_resample, bool& resampled) {
  const TaskGeometry& g = ctx_.geometry;
  const DecodedState d = g.decode(s);
  Pass p(*this, s, d, may_resample, resampled);
  for (const auto& layer : relaxed.relaxed_plan.layers) {
    for (task::ActionId a : layer) {
      const ActionRef r = g.action(a);
      if (r.kind == ActionRef::Kind::Move && alg1_.move(p, r)) return p.out;
      if (r.kind == ActionRef::Kind::MoveHolding && alg1_.move_holding(p, r)) return p.out;
    }
  }
  return p.out;
}

bool GeometricChecker::reject(Pass& p, const std::vector<std::optional<task::FactId>>& facts, Learned kind) {
  for (const auto& f : facts)
    if (f && !p.s.test(*f)) p.out.facts_to_add.push_back(*f);
  if (ctx_.log)
    for (task::FactId f : p.out.facts_to_add)
      std::fprintf(ctx_.log, "  learn %s\n", ctx_.geometry.task().fact_name(f).c_str());
  if (p.out.facts_to_add.empty()) return false;
  stats_.facts += static_cast<long>(p.out.facts_to_add.size());
  if (ctx_.lemmas && keep_ && kind == Learned::IsCrit)
    for (task::FactId f : p.out.facts_to_add) ctx_.lemmas->learn(placement_, f);
  p.out.accepted = false;
  ++stats_.rejections;
  switch (kind) {
    case Learned::IsCrit: ++stats_.iscrit; break;
    case Learned::UnReach: ++stats_.unreach; break;
    case Learned::Infeas: ++stats_.infeas; break;
  }
  return true;
}

// Objects in the way only where this relaxed plan carried them: their places are sampled again and the
// check is redone.
void GeometricChecker::resample(Pass& p, const std::vector<int>& misplaced) {
  for (int b : misplaced) ctx_.slots.forget_in_the_way(b, p.carried[b]);
  p.resampled = true;
}



}  // namespace htamp::tamp
