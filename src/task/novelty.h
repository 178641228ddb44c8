// Novelty of states within partitions (for best-first search's novelty open list).
//
// A state's novelty within a partition (in best-first search: the states with the same h) is 1 when
// it makes some fact true that no state recorded in that partition had, 2 when it has no such fact
// but some pair of true facts no recorded state had together, and 3 otherwise. Recording a state
// marks its facts and pairs as seen in its partition. Pairs are tracked only for tasks with at most
// `max_pair_facts` facts (their table grows with the square of the facts); beyond that, novelty is 1
// or 3. Deterministic: it depends only on the sequence of states recorded.
#pragma once

#include <cstdint>
#include <vector>

#include "task/state.h"

namespace htamp::task {

class NoveltyTable {
 public:
  explicit NoveltyTable(int num_facts, int max_pair_facts = 400)
      : n_(num_facts), pairs_(num_facts <= max_pair_facts) {}

  // The state's novelty in `partition` (>= 0), recording it there.
  int record(const State& s, int partition) {
    if (partition >= static_cast<int>(facts_.size())) {
      facts_.resize(partition + 1);
      pair_words_.resize(partition + 1);
    }
    std::vector<uint64_t>& seen = facts_[partition];
    if (seen.empty()) seen.assign((n_ + 63) / 64, 0);
    true_facts_.clear();
    for (FactId f = 0; f < n_; ++f)
      if (s.test(f)) true_facts_.push_back(f);
    int novelty = 3;
    for (FactId f : true_facts_) {
      uint64_t bit = uint64_t{1} << (f & 63);
      if (!(seen[f >> 6] & bit)) {
        seen[f >> 6] |= bit;
        novelty = 1;
      }
    }
    if (!pairs_) return novelty;
    std::vector<uint64_t>& pairs = pair_words_[partition];
    if (pairs.empty()) pairs.assign((static_cast<size_t>(n_) * n_ + 63) / 64, 0);
    for (size_t i = 0; i < true_facts_.size(); ++i)
      for (size_t j = i + 1; j < true_facts_.size(); ++j) {
        size_t k = static_cast<size_t>(true_facts_[i]) * n_ + true_facts_[j];
        uint64_t bit = uint64_t{1} << (k & 63);
        if (!(pairs[k >> 6] & bit)) {
          pairs[k >> 6] |= bit;
          if (novelty > 2) novelty = 2;
        }
      }
    return novelty;
  }

 private:
  int n_;
  bool pairs_;
  std::vector<std::vector<uint64_t>> facts_;       // per partition: facts seen
  std::vector<std::vector<uint64_t>> pair_words_;  // per partition: pairs seen (i < j, at i * n + j)
  std::vector<FactId> true_facts_;
};

}  // namespace htamp::task
