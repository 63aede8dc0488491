// The lockstep join of two input streams by step number: a stage computes step k once both of
// its inputs for k have arrived, in order, each exactly once. Older entries are dropped when step
// k is taken (a late duplicate can never be used). Pure: no middleware include, unit-tested.
#pragma once

#include <cstdint>
#include <iterator>
#include <map>
#include <optional>
#include <utility>

namespace stt::dds {

template <class First, class Second>
class SeqJoin {
 public:
  void push_first(std::int64_t seq, First value) { first_[seq] = std::move(value); }
  void push_second(std::int64_t seq, Second value) { second_[seq] = std::move(value); }
  bool has_first(std::int64_t seq) const { return first_.count(seq) != 0; }
  bool has_second(std::int64_t seq) const { return second_.count(seq) != 0; }
  std::size_t pending() const { return first_.size() + second_.size(); }

  // Both values of step `seq` once both arrived (and everything up to `seq` is forgotten);
  // nullopt otherwise, leaving everything in place.
  std::optional<std::pair<First, Second>> take(std::int64_t seq) {
    const auto a = first_.find(seq);
    const auto b = second_.find(seq);
    if (a == first_.end() || b == second_.end()) return std::nullopt;
    std::pair<First, Second> out{std::move(a->second), std::move(b->second)};
    first_.erase(first_.begin(), std::next(a));
    second_.erase(second_.begin(), std::next(b));
    return out;
  }

 private:
  std::map<std::int64_t, First> first_;
  std::map<std::int64_t, Second> second_;
};

}  // namespace stt::dds
