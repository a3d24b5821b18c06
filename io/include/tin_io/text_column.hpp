// A column of short texts (point numbers, descriptions) stored as one
// character buffer and the end offset of each entry, so that a million survey
// points cost two allocations rather than a million: a std::string per point
// took 32 bytes plus a heap block for every text longer than 15 bytes, and
// filling and freeing them was a third of the time of reading a PNEZD file.
//
// Entries are read as std::string_view, valid until the column next grows.
#pragma once

#include <cstddef>
#include <cstdint>
#include <iterator>
#include <string>
#include <string_view>
#include <vector>

namespace tin::io {

class TextColumn {
 public:
  std::size_t size() const { return ends_.size(); }
  bool empty() const { return ends_.empty(); }
  // Characters of all entries together.
  std::size_t text_bytes() const { return chars_.size(); }

  std::string_view operator[](std::size_t i) const {
    const std::size_t begin = i == 0 ? 0 : ends_[i - 1];
    return std::string_view(chars_.data() + begin, ends_[i] - begin);
  }

  void push_back(std::string_view text) {
    chars_.append(text);
    ends_.push_back(chars_.size());
  }
  // Room for `entries` entries of `bytes` characters in all.
  void reserve(std::size_t entries, std::size_t bytes = 0) {
    ends_.reserve(entries);
    chars_.reserve(bytes);
  }
  // Shrinks, or grows with empty entries.
  void resize(std::size_t n) {
    if (n < ends_.size()) {
      ends_.resize(n);
      chars_.resize(n == 0 ? 0 : ends_.back());
    } else {
      ends_.resize(n, chars_.size());
    }
  }
  void append(const TextColumn& more) {
    const std::size_t base = chars_.size();
    chars_ += more.chars_;
    ends_.reserve(ends_.size() + more.ends_.size());
    for (const std::uint64_t end : more.ends_) ends_.push_back(base + end);
  }
  void clear() {
    chars_.clear();
    ends_.clear();
  }
  // Gives the memory back (clear() keeps it).
  void release() {
    std::string().swap(chars_);
    std::vector<std::uint64_t>().swap(ends_);
  }
  // The entries as strings, for consumers that keep them one by one.
  std::vector<std::string> strings() const {
    std::vector<std::string> out;
    out.reserve(size());
    for (std::size_t i = 0; i < size(); ++i) out.emplace_back((*this)[i]);
    return out;
  }

  // Equal entries in the same order (the offsets and characters then agree).
  friend bool operator==(const TextColumn&, const TextColumn&) = default;

  class const_iterator {
   public:
    using iterator_category = std::forward_iterator_tag;
    using value_type = std::string_view;
    using difference_type = std::ptrdiff_t;
    using pointer = void;
    using reference = std::string_view;

    const_iterator() = default;
    const_iterator(const TextColumn* column, std::size_t i) : column_(column), i_(i) {}
    std::string_view operator*() const { return (*column_)[i_]; }
    const_iterator& operator++() {
      ++i_;
      return *this;
    }
    const_iterator operator++(int) {
      const_iterator before = *this;
      ++i_;
      return before;
    }
    friend bool operator==(const const_iterator& a, const const_iterator& b) { return a.i_ == b.i_; }

   private:
    const TextColumn* column_ = nullptr;
    std::size_t i_ = 0;
  };
  const_iterator begin() const { return {this, 0}; }
  const_iterator end() const { return {this, size()}; }

 private:
  std::string chars_;
  std::vector<std::uint64_t> ends_;  // ends_[i]: one past entry i in chars_
};

}  // namespace tin::io
