// A small ring of messages reused once no subscriber holds them any more, so a node can publish
// shared pointers (handed over without serialisation inside a nodelet manager) without a heap
// allocation per sample. One producer per pool (the callback or thread that owns it). Used by the
// driver and by pdr_fusion's nodes.
//
// Safe across threads: a subscriber only ever releases its reference (boost::shared_ptr's
// decrement is acquire-release and use_count() an acquire load), so a message seen with
// use_count() == 1 is held by the pool alone and may be rewritten.
#pragma once

#include <boost/make_shared.hpp>
#include <boost/shared_ptr.hpp>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace pdr_driver {

template <typename M>
class MessagePool {
 public:
  explicit MessagePool(std::size_t capacity = 16) {
    pool_.reserve(capacity);
    for (std::size_t k = 0; k < capacity; ++k) pool_.push_back(boost::make_shared<M>());
  }

  // A message no one else holds (its fields as last written: overwrite every field you use), or,
  // when every pooled one is still queued downstream, a new one (counted in misses()).
  boost::shared_ptr<M> acquire() {
    for (std::size_t k = 0; k < pool_.size(); ++k) {
      next_ = next_ + 1 == pool_.size() ? 0 : next_ + 1;
      if (pool_[next_].use_count() == 1) return pool_[next_];
    }
    ++misses_;
    return boost::make_shared<M>();
  }

  std::uint64_t misses() const { return misses_; }

 private:
  std::vector<boost::shared_ptr<M>> pool_;
  std::size_t next_ = 0;
  std::uint64_t misses_ = 0;
};

}  // namespace pdr_driver
