#include "task/mutexes.h"

#include <algorithm>

namespace htamp::task {

namespace {

// Adds of an action part as the state sees them: its adds and the complements of its deletes
// ("not-f" becomes true); deletes likewise: its deletes and the complements of its adds.
void effective(const Task& task, const std::vector<FactId>& add, const std::vector<FactId>& del,
               std::vector<FactId>& out_add, std::vector<FactId>& out_del) {
  for (FactId f : add) {
    out_add.push_back(f);
    if (task.facts[f].complement >= 0) out_del.push_back(task.facts[f].complement);
  }
  for (FactId f : del) {
    out_del.push_back(f);
    if (task.facts[f].complement >= 0) out_add.push_back(task.facts[f].complement);
  }
}

}  // namespace

MutexTable::MutexTable(const Task& task, const State& start, const Deadline& deadline, int max_facts) {
  *this = H2Reachability(task, max_facts).run(start, deadline);
}

bool MutexTable::pairwise_reachable(const std::vector<FactId>& facts) const {
  for (size_t x = 0; x < facts.size(); ++x)
    for (size_t y = x; y < facts.size(); ++y)
      if (mutex(facts[x], facts[y])) return false;
  return true;
}

H2Reachability::H2Reachability(const Task& task, int max_facts) {
  const int n = task.num_facts();
  if (n == 0 || n > max_facts) return;
  n_ = n;
  words_ = (static_cast<size_t>(n) + 63) / 64;
  // Per action: the unconditional part and one part per conditional effect; co_added_ holds all the
  // facts the action may add together (every effect may fire).
  for (const GroundAction& a : task.actions) {
    std::vector<uint64_t> all(words_, 0);
    Part base;
    base.pre = a.pre;
    effective(task, a.add, a.del, base.add, base.del);
    for (FactId f : base.add) all[f >> 6] |= uint64_t{1} << (f & 63);
    std::vector<Part> effects;
    for (const ConditionalEffect& e : a.conditional) {
      Part p;
      p.pre = a.pre;
      p.pre.insert(p.pre.end(), e.condition.begin(), e.condition.end());
      p.del = base.del;
      effective(task, e.add, e.del, p.add, p.del);
      for (FactId f : p.add) all[f >> 6] |= uint64_t{1} << (f & 63);
      effects.push_back(std::move(p));
    }
    effects.push_back(std::move(base));
    for (Part& p : effects) {
      std::sort(p.pre.begin(), p.pre.end());
      p.pre.erase(std::unique(p.pre.begin(), p.pre.end()), p.pre.end());
      std::sort(p.del.begin(), p.del.end());
      // A fact both added and deleted by one part ends up added (adds win, see successor.h).
      std::vector<FactId> del;
      for (FactId f : p.del)
        if (std::find(p.add.begin(), p.add.end(), f) == p.add.end()) del.push_back(f);
      p.del = std::move(del);
      if (p.add.empty()) continue;
      p.action = static_cast<int>(co_added_.size());
      parts_.push_back(std::move(p));
    }
    co_added_.push_back(std::move(all));
  }
}

MutexTable H2Reachability::run(const State& start, const Deadline& deadline) const {
  MutexTable table;
  if (usable()) fixpoint(table, start, deadline, nullptr);
  return table;
}

bool H2Reachability::pairwise_reachable_from(const State& start, const std::vector<FactId>& facts,
                                             const Deadline& deadline) const {
  if (!usable()) return true;
  MutexTable table;
  fixpoint(table, start, deadline, &facts);
  return table.pairwise_reachable(facts);
}

void H2Reachability::fixpoint(MutexTable& table, const State& start, const Deadline& deadline,
                              const std::vector<FactId>* stop_facts) const {
  const int n = n_;
  const size_t words = words_;
  table.n_ = n;
  table.words_ = words;
  std::vector<uint64_t>& pairs = table.pairs_;
  pairs.assign(static_cast<size_t>(n) * words, 0);
  auto row = [&](FactId f) { return pairs.data() + static_cast<size_t>(f) * words; };
  auto test = [&](FactId a, FactId b) { return (row(a)[b >> 6] >> (b & 63)) & 1u; };

  for (FactId a = 0; a < n; ++a)
    if (start.test(a))
      for (FactId b = 0; b < n; ++b)
        if (start.test(b)) row(a)[b >> 6] |= uint64_t{1} << (b & 63);

  std::vector<uint64_t> survivors(words);
  for (bool changed = true; changed;) {
    deadline.check();
    if (stop_facts && table.pairwise_reachable(*stop_facts)) return;
    changed = false;
    for (const Part& p : parts_) {
      bool applicable = true;
      for (size_t x = 0; x < p.pre.size() && applicable; ++x)
        for (size_t y = x; y < p.pre.size() && applicable; ++y) applicable = test(p.pre[x], p.pre[y]);
      if (!applicable) continue;
      // Facts that can hold together with the whole precondition and survive the part.
      if (p.pre.empty()) {
        for (size_t w = 0; w < words; ++w) survivors[w] = 0;
        for (FactId f = 0; f < n; ++f)
          if (test(f, f)) survivors[f >> 6] |= uint64_t{1} << (f & 63);
      } else {
        const uint64_t* first = row(p.pre[0]);
        std::copy(first, first + words, survivors.begin());
        for (size_t x = 1; x < p.pre.size(); ++x) {
          const uint64_t* r = row(p.pre[x]);
          for (size_t w = 0; w < words; ++w) survivors[w] &= r[w];
        }
      }
      for (FactId f : p.del) survivors[f >> 6] &= ~(uint64_t{1} << (f & 63));
      const std::vector<uint64_t>& together = co_added_[p.action];
      for (FactId f : p.add) {
        uint64_t* r = row(f);
        for (size_t w = 0; w < words; ++w) {
          uint64_t bits = r[w] | survivors[w] | together[w];
          if (bits != r[w]) {
            // Keep the matrix symmetric: every new bit b in row f also sets bit f in row b.
            uint64_t fresh = bits & ~r[w];
            r[w] = bits;
            changed = true;
            while (fresh) {
              FactId b = static_cast<FactId>(w * 64) + __builtin_ctzll(fresh);
              fresh &= fresh - 1;
              row(b)[f >> 6] |= uint64_t{1} << (f & 63);
            }
          }
        }
      }
    }
  }
}

}  // namespace htamp::task
