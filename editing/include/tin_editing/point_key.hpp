// The name of a keyed point: a survey point number, a VTK id, or the exact
// bytes of a point's coordinates. Keys up to 30 bytes live inside the object
// (a coordinate key is 16 bytes, most point numbers a few), so that the
// millions of keys of a large TIN cost no allocation each, which std::string
// (15 bytes inline) would.
#pragma once

#include <cstdint>
#include <cstring>
#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <string_view>

namespace tin::editing {

class PointKey {
 public:
  PointKey() { inline_[0] = '\0'; }
  PointKey(std::string_view text) { assign(text); }  // NOLINT: keys convert from text
  PointKey(const std::string& text) : PointKey(std::string_view(text)) {}
  PointKey(const char* text) : PointKey(std::string_view(text)) {}
  PointKey(const PointKey& other) { assign(other.view()); }
  PointKey(PointKey&& other) noexcept { take(other); }
  PointKey& operator=(const PointKey& other) {
    if (this != &other) {
      PointKey copy(other);
      release();
      take(copy);
    }
    return *this;
  }
  PointKey& operator=(PointKey&& other) noexcept {
    if (this != &other) {
      release();
      take(other);
    }
    return *this;
  }
  ~PointKey() { release(); }

  std::string_view view() const {
    return size_ == kOnHeap ? std::string_view(heap_.data, heap_.size) : std::string_view(inline_, size_);
  }
  std::string str() const { return std::string(view()); }
  bool empty() const { return view().empty(); }
  friend bool operator==(const PointKey& a, const PointKey& b) { return a.view() == b.view(); }
  friend std::ostream& operator<<(std::ostream& out, const PointKey& key) { return out << key.view(); }

 private:
  static constexpr std::size_t kInline = 30;
  static constexpr std::uint8_t kOnHeap = 0xFF;
  struct Heap {
    char* data;
    std::size_t size;
  };

  void assign(std::string_view text) {
    if (text.size() <= kInline) {
      std::memcpy(inline_, text.data(), text.size());
      size_ = static_cast<std::uint8_t>(text.size());
    } else {
      heap_.data = new char[text.size()];
      std::memcpy(heap_.data, text.data(), text.size());
      heap_.size = text.size();
      size_ = kOnHeap;
    }
  }
  void take(PointKey& other) noexcept {
    std::memcpy(static_cast<void*>(this), &other, sizeof(PointKey));
    other.size_ = 0;
  }
  void release() noexcept {
    if (size_ == kOnHeap) delete[] heap_.data;
    size_ = 0;
  }

  union {
    char inline_[kInline];
    Heap heap_;
  };
  std::uint8_t size_ = 0;
};

struct PointKeyHash {
  std::size_t operator()(const PointKey& key) const noexcept { return std::hash<std::string_view>{}(key.view()); }
};

}  // namespace tin::editing
