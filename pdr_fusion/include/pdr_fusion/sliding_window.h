// The samples of a sliding time window, oldest first: a ring buffer that doubles when full, so
// that after the first seconds no sample allocates (std::deque allocates and frees blocks as it
// slides). Used by the moving detector's variance window, the attitude's gravity window and the
// heading's provisional stationary samples.
#pragma once

#include <cstddef>
#include <vector>

namespace pdr_fusion {

template <typename T>
class SlidingWindow {
 public:
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  const T& front() const { return ring_[head_]; }
  // The i-th oldest sample, i < size().
  const T& operator[](std::size_t i) const { return ring_[(head_ + i) & (capacity_ - 1)]; }
  void clear() { head_ = size_ = 0; }

  // Appends `value` as the newest sample (amortised O(1)).
  void pushBack(const T& value) {
    if (size_ == capacity_) grow();
    // The capacity is a power of two: wrapping is a mask (every sample, twice per window).
    ring_[(head_ + size_) & (capacity_ - 1)] = value;
    ++size_;
  }
  // Drops the oldest sample; the window must not be empty.
  void popFront() {
    head_ = (head_ + 1) & (capacity_ - 1);
    --size_;
  }

 private:
  void grow() {
    const std::size_t bigger_capacity = capacity_ == 0 ? 64 : 2 * capacity_;
    std::vector<T> bigger(bigger_capacity);
    for (std::size_t i = 0; i < size_; ++i) bigger[i] = ring_[(head_ + i) & (capacity_ - 1)];
    ring_.swap(bigger);
    capacity_ = bigger_capacity;
    head_ = 0;
  }

  std::vector<T> ring_;
  std::size_t capacity_ = 0;  // ring_.size(), a power of two (or 0)
  std::size_t head_ = 0, size_ = 0;
};

}  // namespace pdr_fusion
