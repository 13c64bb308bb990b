// The last N values of a running quantity (the step detector's periods, amplitudes, troughs,
// sways and activities: one value per step) with their median. A ring buffer in place: no
// allocation, however the history slides. The median is computed when it is asked for after a
// change and kept until the next change (the detector reads it several times per step and
// every sample for the amplitude floor, while the values change once per step).
#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <limits>

namespace pdr_fusion {

template <std::size_t N>
class BoundedHistory {
  static_assert(N > 0, "a history holds at least one value");

 public:
  static constexpr std::size_t capacity() { return N; }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  bool full() const { return size_ == N; }
  // The i-th oldest value, i < size().
  double operator[](std::size_t i) const { return ring_[slot(i)]; }
  // The newest value; the history must not be empty.
  double newest() const { return (*this)[size_ - 1]; }

  // Appends `value` as the newest; beyond N values the oldest drops out.
  void push(double value) {
    if (size_ == N) {
      ring_[head_] = value;  // over the oldest, which drops out
      head_ = slot(1);
    } else {
      ring_[slot(size_)] = value;
      ++size_;
    }
    median_valid_ = false;
  }
  // Drops the newest value; the history must not be empty.
  void popNewest() {
    --size_;
    median_valid_ = false;
  }
  void clear() {
    head_ = size_ = 0;
    median_valid_ = false;
  }

  // The median: the middle value, the upper of the two middle ones for an even count (the
  // element at size() / 2 of the sorted values); NaN when empty. nth_element over the values
  // oldest first, as over a std::deque of them: the same element, -0.0 and NaN included.
  double median() const {
    if (!median_valid_) {
      median_ = computeMedian();
      median_valid_ = true;
    }
    return median_;
  }

 private:
  // The slot of the i-th oldest value, i <= N (head_ < N: one subtraction wraps it).
  std::size_t slot(std::size_t i) const {
    const std::size_t j = head_ + i;
    return j < N ? j : j - N;
  }
  double computeMedian() const {
    if (size_ == 0) return std::numeric_limits<double>::quiet_NaN();
    std::array<double, N> sorted;
    for (std::size_t i = 0; i < size_; ++i) sorted[i] = (*this)[i];
    double* const middle = sorted.data() + size_ / 2;
    std::nth_element(sorted.data(), middle, sorted.data() + size_);
    return *middle;
  }

  std::array<double, N> ring_{};
  std::size_t head_ = 0, size_ = 0;  // the oldest value's slot, the count
  mutable double median_ = 0.0;
  mutable bool median_valid_ = false;
};

}  // namespace pdr_fusion
