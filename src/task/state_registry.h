// Closed list of states: each distinct state stored once, packed in one array, found by hash.
// Ids are dense (0, 1, 2, ...) so searches keep their per-node data in plain vectors.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "task/state.h"

namespace htamp::task {

class StateRegistry {
 public:
  explicit StateRegistry(int num_facts);

  // Id of the state, and whether it was new.
  std::pair<int, bool> insert(const State& s);
  // -1 if absent.
  int find(const State& s) const;
  State get(int id) const;
  int size() const { return count_; }
  void clear();

 private:
  const uint64_t* words_of(int id) const { return &arena_[static_cast<size_t>(id) * words_per_state_]; }
  size_t slot_for(const uint64_t* w, size_t hash) const;
  void grow();

  size_t words_per_state_;
  int num_facts_;
  std::vector<uint64_t> arena_;
  std::vector<size_t> hashes_;
  std::vector<int> table_;  // open addressing, -1 empty
  int count_ = 0;
};

}  // namespace htamp::task
