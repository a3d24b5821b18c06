// Slots indexed by handle, held as a std::vector would hold them, with one
// thing a vector cannot do: lend a stretch of its storage to another
// SlotArray. A batch built in halves on two threads (Options::build_threads)
// runs the right half's triangulation in stretches of the whole's own
// arrays, so that the merge neither copies that half nor holds it twice: at
// 10^7 points the copy was a quarter of a gigabyte at the peak.
//
// The storage is a std::vector whose elements may run ahead of the slots in
// use (size()): a stretch lent beyond size() is built before it is lent,
// so that the borrower only assigns to live objects: value-initialized, or
// with LentSlotAllocator left as the allocation gave it (see there). A
// borrowed array owns nothing and cannot outgrow its stretch; the lender
// cannot grow into it while it is out. Either one's push_back past its limit
// throws std::length_error instead of writing over the other's slots.
#pragma once

#include <algorithm>
#include <cstddef>
#include <limits>
#include <memory>
#include <span>
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <vector>

namespace tin {

// An allocator like std::allocator but for one thing: a slot built from
// the tag LeaveUnbuilt is left as the allocation gave it. SlotArray::lend()
// builds a stretch beyond the slots in use that way, so that the borrower's
// first writes touch its pages, on the borrower's thread: value-initializing
// the 480 MB of triangle slots that a batch of 10^7 points built in halves
// lends its right half took 0.37 s on one thread before both halves
// started. Its slots are objects of an implicit-lifetime type, created by
// the allocation; each is written before it is read (a borrower fills its
// slots by push_back, and take_back() fills the lender's gap).
struct LeaveUnbuilt {};

template <class T>
struct LentSlotAllocator {
  using value_type = T;
  LentSlotAllocator() = default;
  template <class U>
  LentSlotAllocator(const LentSlotAllocator<U>&) noexcept {}
  T* allocate(std::size_t count) { return std::allocator<T>().allocate(count); }
  void deallocate(T* slots, std::size_t count) noexcept { std::allocator<T>().deallocate(slots, count); }
  template <class U>
  void construct(U*, LeaveUnbuilt) noexcept {
    static_assert(std::is_trivially_copyable_v<U> && std::is_trivially_destructible_v<U>);
  }
  template <class U, class... Args>
    requires(!(std::is_same_v<std::remove_cvref_t<Args>, LeaveUnbuilt> || ...))
  void construct(U* slot, Args&&... args) {
    ::new (static_cast<void*>(slot)) U(std::forward<Args>(args)...);
  }
  template <class U>
  friend bool operator==(const LentSlotAllocator&, const LentSlotAllocator<U>&) noexcept {
    return true;
  }
};

template <class T, class Allocator = std::allocator<T>>
class SlotArray {
  static_assert(std::is_trivially_copyable_v<T> && std::is_trivially_destructible_v<T>,
                "slots are copied and abandoned as bytes");

 public:
  using value_type = T;

  using Storage = std::vector<T, Allocator>;

  SlotArray() = default;
  explicit SlotArray(Storage&& slots) { *this = std::move(slots); }
  SlotArray(SlotArray&& other) noexcept { swap(other); }
  SlotArray& operator=(SlotArray&& other) noexcept {
    SlotArray(std::move(other)).swap(*this);
    return *this;
  }
  SlotArray& operator=(Storage&& slots) {
    SlotArray adopted;
    adopted.storage_ = std::move(slots);
    adopted.data_ = adopted.storage_.data();
    adopted.size_ = adopted.built_ = adopted.storage_.size();
    swap(adopted);
    return *this;
  }
  SlotArray(const SlotArray&) = delete;
  SlotArray& operator=(const SlotArray&) = delete;

  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  // The slots its storage has room for (none in a borrowed array), for memory_usage().
  std::size_t capacity() const { return storage_.capacity(); }
  T& operator[](std::size_t i) { return data_[i]; }
  const T& operator[](std::size_t i) const { return data_[i]; }
  T* data() { return data_; }
  const T* data() const { return data_; }
  T* begin() { return data_; }
  T* end() { return data_ + size_; }
  const T* begin() const { return data_; }
  const T* end() const { return data_ + size_; }
  T& back() { return data_[size_ - 1]; }
  operator std::span<const T>() const { return {data_, size_}; }

  void push_back(const T& value) {
    if (size_ < built_ && size_ < limit_) {
      data_[size_++] = value;
      return;
    }
    // At the end of the built storage: the vector's own growth, which is as
    // cheap as a push_back is on the hot paths of insertion.
    if (size_ >= limit_ || !owns_storage()) throw std::length_error(kFull);
    storage_.push_back(value);
    data_ = storage_.data();
    built_ = ++size_;
  }
  void pop_back() { --size_; }
  void clear() { size_ = 0; }
  void reserve(std::size_t count) {
    if (count > limit_) throw std::length_error(kFull);
    if (owns_storage()) reserve_storage(count);
  }
  void resize(std::size_t count, const T& value = T{}) {
    if (count > limit_) throw std::length_error(kFull);
    if (count > size_) {
      // Slots built earlier and since dropped hold stale values: reset them.
      std::fill(data_ + size_, data_ + std::min(count, built_), value);
      if (count > built_) build_storage(count, value);
    }
    size_ = count;
  }
  void assign(std::size_t count, const T& value) {
    size_ = 0;
    resize(count, value);
  }
  void append(std::span<const T> slots) {
    const std::size_t first = size_;
    resize(size_ + slots.size());
    std::copy(slots.begin(), slots.end(), data_ + first);
  }

  // The slots of this array as a std::vector, without a copy (this array
  // must own its storage and have nothing lent). It is left empty.
  Storage release() && {
    if (!owns_storage() || lent_count_ > 0) throw std::logic_error("tin: a lent or borrowed slot array released");
    storage_.resize(size_);
    Storage slots = std::move(storage_);
    *this = SlotArray();
    return slots;
  }

  // Lends slots [offset, offset + count) of this array's storage as an
  // array that borrows them. Either they are all in use here, and the
  // borrower starts with them (size() == count), or they all lie at or
  // beyond size(), and the borrower starts empty, to fill them by
  // push_back; the storage up to them is built now (this array's own
  // growth stops at offset while they are out). Give them back with
  // take_back() before this array grows or is released.
  SlotArray lend(std::size_t offset, std::size_t count) {
    if (!owns_storage() || lent_count_ > 0) throw std::logic_error("tin: a slot array lent twice, or a borrowed one lent");
    const bool in_use = offset + count <= size_;
    if (!in_use && offset < size_) throw std::logic_error("tin: lent slots straddle the end of those in use");
    if (offset + count > built_) {
      if constexpr (std::is_same_v<Allocator, LentSlotAllocator<T>>)
        build_storage(offset + count, LeaveUnbuilt{});
      else
        build_storage(offset + count, T{});
    }
    SlotArray borrowed;
    borrowed.data_ = data_ + offset;
    borrowed.size_ = in_use ? count : 0;
    borrowed.built_ = borrowed.limit_ = count;
    borrowed.lent_from_ = offset;
    lent_offset_ = offset;
    lent_count_ = count;
    lent_in_use_ = in_use;
    limit_ = in_use ? size_ : offset;
    return borrowed;
  }

  // Takes back the slots lent to `borrowed`. Slots lent from beyond size()
  // become this array's, as many as the borrower filled, after those from
  // size() to the lent offset, which hold T{}.
  void take_back(SlotArray&& borrowed) {
    if (lent_count_ == 0 || borrowed.data_ != data_ + lent_offset_ || borrowed.owns_storage())
      throw std::logic_error("tin: slots taken back that this array did not lend");
    if (!lent_in_use_) {
      std::fill(data_ + size_, data_ + lent_offset_, T{});
      size_ = lent_offset_ + borrowed.size_;
    }
    lent_count_ = 0;
    limit_ = kUnlimited;
    borrowed = SlotArray();
  }

 private:
  static constexpr std::size_t kUnlimited = std::numeric_limits<std::size_t>::max();
  static constexpr const char* kFull = "tin: a slot array outgrew the slots lent to it, or grew into those it lent";

  bool owns_storage() const { return lent_from_ == kUnlimited; }
  void reserve_storage(std::size_t count) {
    storage_.reserve(count);
    data_ = storage_.data();
  }
  // Constructs the storage's elements up to `count` (only an owner grows),
  // each from `value`: a T, or with LentSlotAllocator the tag LeaveUnbuilt
  // (a slot at a time: a range insert would also have to compile
  // assignments from the tag).
  template <class Value>
  void build_storage(std::size_t count, const Value& value) {
    if (!owns_storage()) throw std::length_error(kFull);
    if (count > storage_.capacity()) reserve_storage(std::max(count, 2 * storage_.capacity()));
    if constexpr (std::is_same_v<Value, LeaveUnbuilt>)
      while (storage_.size() < count) storage_.emplace_back(value);
    else
      storage_.resize(count, value);
    data_ = storage_.data();
    built_ = count;
  }
  void swap(SlotArray& other) noexcept {
    storage_.swap(other.storage_);
    std::swap(data_, other.data_);
    std::swap(size_, other.size_);
    std::swap(built_, other.built_);
    std::swap(limit_, other.limit_);
    std::swap(lent_from_, other.lent_from_);
    std::swap(lent_offset_, other.lent_offset_);
    std::swap(lent_count_, other.lent_count_);
    std::swap(lent_in_use_, other.lent_in_use_);
  }

  Storage storage_;  // Empty in a borrowed array.
  T* data_ = nullptr;
  std::size_t size_ = 0;               // Slots in use.
  std::size_t built_ = 0;              // Slots constructed in the storage (a borrowed array's length).
  std::size_t limit_ = kUnlimited;     // How many slots push_back may reach.
  std::size_t lent_from_ = kUnlimited;  // In a borrowed array, its offset in the lender's storage.
  std::size_t lent_offset_ = 0, lent_count_ = 0;  // What this array has lent out, if anything.
  bool lent_in_use_ = false;
};

}  // namespace tin
