// Mean, standard deviation and maximum of a stream of values in one pass
// (Welford), mergeable across runs (Chan et al.), so that the per-point moves
// of a million-point run need no storage.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace tin::cli::experiments {

class RunningStatistics {
 public:
  void add(double value) {
    ++count_;
    const double delta = value - mean_;
    mean_ += delta / double(count_);
    squares_ += delta * (value - mean_);
    max_ = count_ == 1 ? value : std::max(max_, value);
  }

  void merge(const RunningStatistics& other) {
    if (other.count_ == 0) return;
    if (count_ == 0) {
      *this = other;
      return;
    }
    const double total = double(count_ + other.count_);
    const double delta = other.mean_ - mean_;
    squares_ += other.squares_ + delta * delta * double(count_) * double(other.count_) / total;
    mean_ += delta * double(other.count_) / total;
    count_ += other.count_;
    max_ = std::max(max_, other.max_);
  }

  std::uint64_t count() const { return count_; }
  double mean() const { return mean_; }
  double max() const { return max_; }
  // The sample standard deviation (n - 1 in the denominator); 0 for fewer than two values.
  double standard_deviation() const { return count_ > 1 ? std::sqrt(squares_ / double(count_ - 1)) : 0.0; }

 private:
  std::uint64_t count_ = 0;
  double mean_ = 0.0;
  double squares_ = 0.0;  // Sum of squared deviations from the running mean.
  double max_ = 0.0;
};

}  // namespace tin::cli::experiments
