// The samples of a sliding time window, oldest first: a ring buffer that doubles when full, so
// that after the first seconds no sample allocates (std::deque allocates and frees blocks as it
// slides). Used by the moving detector's variance window and the attitude's gravity window.
#pragma once

#include <algorithm>
#include <cstddef>
#include <vector>

namespace pdr_fusion {

template <typename T>
class SlidingWindow {
 public:
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  const T& front() const { return ring_[head_]; }
  void clear() { head_ = size_ = 0; }

  // Appends `value` as the newest sample (amortised O(1)).
  void pushBack(const T& value) {
    if (size_ == ring_.size()) grow();
    std::size_t tail = head_ + size_;
    if (tail >= ring_.size()) tail -= ring_.size();
    ring_[tail] = value;
    ++size_;
  }
  // Drops the oldest sample; the window must not be empty.
  void popFront() {
    if (++head_ == ring_.size()) head_ = 0;
    --size_;
  }

 private:
  void grow() {
    std::vector<T> bigger;
    bigger.reserve(std::max<std::size_t>(64, 2 * ring_.size()));
    for (std::size_t i = 0; i < size_; ++i) bigger.push_back(ring_[(head_ + i) % ring_.size()]);
    bigger.resize(bigger.capacity());
    ring_.swap(bigger);
    head_ = 0;
  }

  std::vector<T> ring_;
  std::size_t head_ = 0, size_ = 0;
};

}  // namespace pdr_fusion
