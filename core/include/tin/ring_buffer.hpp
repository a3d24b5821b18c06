// A queue that grows at the back and is cut at the front, in one array: the
// shape of a bounded history (the journal's versions, an editor's key
// changes), which gains an item and drops the oldest at every edit.
//
// std::deque served before; its size(), asked several times an edit, is a
// difference of iterators across its blocks (a dozen instructions with a
// division each time), and its generic resize and range insert were a
// sixth of an editor's own work. Here the size is a subtraction and an
// item is at (first + i) mod a power of two. The array doubles when full,
// so it holds at most twice the most items ever held at once.
#pragma once

#include <cassert>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <utility>
#include <vector>

namespace tin {

template <class T>
class RingBuffer {
 public:
  std::size_t size() const { return static_cast<std::size_t>(end_ - begin_); }
  bool empty() const { return end_ == begin_; }

  T& operator[](std::size_t i) {
    assert(i < size());
    return items_[(begin_ + i) & mask_];
  }
  const T& operator[](std::size_t i) const {
    assert(i < size());
    return items_[(begin_ + i) & mask_];
  }
  T& front() { return (*this)[0]; }
  const T& front() const { return (*this)[0]; }
  T& back() { return (*this)[size() - 1]; }
  const T& back() const { return (*this)[size() - 1]; }

  void push_back(T item) {
    if (size() == items_.size()) grow();
    items_[end_ & mask_] = std::move(item);
    ++end_;
  }
  void pop_front() {
    assert(!empty());
    release(items_[begin_ & mask_]);
    ++begin_;
  }
  // Keeps the first `count` items (count <= size()).
  void truncate(std::size_t count) {
    assert(count <= size());
    while (size() > count) {
      --end_;
      release(items_[end_ & mask_]);
    }
  }
  void clear() {
    items_.clear();
    mask_ = 0;
    begin_ = end_ = 0;
  }

 private:
  // A dropped item lets go of what it owns now (a long key's bytes), as the
  // deque's did; plain data stays as it is until overwritten.
  static void release(T& item) {
    if constexpr (!std::is_trivially_destructible_v<T>) item = T{};
  }
  void grow() {
    const std::size_t count = size();
    std::vector<T> larger(count == 0 ? 16 : 2 * count);
    for (std::size_t i = 0; i < count; ++i) larger[i] = std::move(items_[(begin_ + i) & mask_]);
    items_ = std::move(larger);
    mask_ = items_.size() - 1;
    begin_ = 0;
    end_ = count;
  }

  std::vector<T> items_;  // A power of two of them, or none.
  std::size_t mask_ = 0;
  std::uint64_t begin_ = 0, end_ = 0;  // Items begin_ to end_ - 1, at their index mod the size.
};

}  // namespace tin
