// A state: the set of true facts as a bit-set (one bit per FactId), hashable and comparable so the
// searches can keep closed lists of them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/seed.h"
#include "task/task.h"

namespace htamp::task {

class State {
 public:
  State() = default;
  explicit State(int num_facts) : words_((num_facts + 63) / 64, 0) {}

  bool test(FactId f) const { return (words_[f >> 6] >> (f & 63)) & 1u; }
  void set(FactId f) { words_[f >> 6] |= uint64_t{1} << (f & 63); }
  void reset(FactId f) { words_[f >> 6] &= ~(uint64_t{1} << (f & 63)); }
  void assign(FactId f, bool value) { value ? set(f) : reset(f); }

  bool contains_all(const std::vector<FactId>& facts) const {
    for (FactId f : facts)
      if (!test(f)) return false;
    return true;
  }

  const std::vector<uint64_t>& words() const { return words_; }
  std::vector<uint64_t>& words() { return words_; }

  bool operator==(const State& other) const { return words_ == other.words_; }
  size_t hash() const { return hash_words(words_.data(), words_.size()); }

  static size_t hash_words(const uint64_t* w, size_t n) {
    uint64_t h = 0x9e3779b97f4a7c15ull ^ n;
    for (size_t i = 0; i < n; ++i) h = hash_combine(h, w[i]);
    return static_cast<size_t>(h ^ (h >> 33));
  }

 private:
  std::vector<uint64_t> words_;
};

struct StateHash {
  size_t operator()(const State& s) const { return s.hash(); }
};

}  // namespace htamp::task
