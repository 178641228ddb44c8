#include "task/state_registry.h"

#include <algorithm>
#include <cstring>

namespace htamp::task {

StateRegistry::StateRegistry(int num_facts)
    : words_per_state_(std::max<size_t>(1, (num_facts + 63) / 64)), num_facts_(num_facts), table_(1024, -1) {}

void StateRegistry::clear() {
  arena_.clear();
  hashes_.clear();
  std::fill(table_.begin(), table_.end(), -1);
  count_ = 0;
}

size_t StateRegistry::slot_for(const uint64_t* w, size_t hash) const {
  size_t mask = table_.size() - 1;
  size_t slot = hash & mask;
  while (true) {
    int id = table_[slot];
    if (id < 0) return slot;
    if (hashes_[id] == hash && std::memcmp(words_of(id), w, words_per_state_ * sizeof(uint64_t)) == 0) return slot;
    slot = (slot + 1) & mask;
  }
}

void StateRegistry::grow() {
  std::vector<int> bigger(table_.size() * 2, -1);
  size_t mask = bigger.size() - 1;
  for (int id = 0; id < count_; ++id) {
    size_t slot = hashes_[id] & mask;
    while (bigger[slot] >= 0) slot = (slot + 1) & mask;
    bigger[slot] = id;
  }
  table_.swap(bigger);
}

std::pair<int, bool> StateRegistry::insert(const State& s) {
  const uint64_t* w = s.words().empty() ? nullptr : s.words().data();
  uint64_t zero = 0;
  if (!w) w = &zero;
  size_t hash = State::hash_words(w, words_per_state_);
  size_t slot = slot_for(w, hash);
  if (table_[slot] >= 0) return {table_[slot], false};
  int id = count_++;
  arena_.insert(arena_.end(), w, w + words_per_state_);
  hashes_.push_back(hash);
  table_[slot] = id;
  if (static_cast<size_t>(count_) * 2 > table_.size()) grow();
  return {id, true};
}

int StateRegistry::find(const State& s) const {
  const uint64_t* w = s.words().empty() ? nullptr : s.words().data();
  uint64_t zero = 0;
  if (!w) w = &zero;
  size_t hash = State::hash_words(w, words_per_state_);
  return table_[slot_for(w, hash)];
}

State StateRegistry::get(int id) const {
  State s(num_facts_);
  if (!s.words().empty()) std::memcpy(s.words().data(), words_of(id), words_per_state_ * sizeof(uint64_t));
  return s;
}

}  // namespace htamp::task
