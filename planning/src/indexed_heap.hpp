#pragma once
// Internal: a 4-ary min-heap over node ids with decrease-key. Each node is in the heap at most
// once, so a search pushes and pops each node once instead of once per improvement.

#include <cstdint>
#include <utility>
#include <vector>

namespace strata::planning::detail {

class IndexedHeap {
 public:
  explicit IndexedHeap(std::size_t nodes) : position_(nodes, kAbsent) {}

  bool empty() const { return heap_.empty(); }

  /// Inserts `node` with `key`, or lowers its key if it is already in the heap.
  void push_or_decrease(std::uint32_t node, double key) {
    std::size_t i = position_[node];
    if (i == kAbsent) {
      i = heap_.size();
      heap_.push_back({key, node});
    } else {
      heap_[i].first = key;
    }
    sift_up(i);
  }

  /// Removes and returns the node with the smallest key.
  std::pair<double, std::uint32_t> pop() {
    const auto top = heap_.front();
    position_[top.second] = kAbsent;
    const auto last = heap_.back();
    heap_.pop_back();
    if (!heap_.empty()) {
      heap_[0] = last;
      position_[last.second] = 0;
      sift_down(0);
    }
    return top;
  }

 private:
  static constexpr std::size_t kAbsent = ~std::size_t{0};

  void place(std::size_t i, const std::pair<double, std::uint32_t>& e) {
    heap_[i] = e;
    position_[e.second] = i;
  }
  void sift_up(std::size_t i) {
    const auto e = heap_[i];
    while (i > 0) {
      const std::size_t parent = (i - 1) / 4;
      if (!(e.first < heap_[parent].first)) break;
      place(i, heap_[parent]);
      i = parent;
    }
    place(i, e);
  }
  void sift_down(std::size_t i) {
    const auto e = heap_[i];
    const std::size_t n = heap_.size();
    for (;;) {
      const std::size_t first = 4 * i + 1;
      if (first >= n) break;
      std::size_t best = first;
      const std::size_t end = first + 4 < n ? first + 4 : n;
      for (std::size_t c = first + 1; c < end; ++c) {
        if (heap_[c].first < heap_[best].first) best = c;
      }
      if (!(heap_[best].first < e.first)) break;
      place(i, heap_[best]);
      i = best;
    }
    place(i, e);
  }

  std::vector<std::pair<double, std::uint32_t>> heap_;
  std::vector<std::size_t> position_;
};

}  // namespace strata::planning::detail
