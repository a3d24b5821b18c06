// A progress bar on standard error for long work, drawn only when standard
// error is a terminal (so logs and pipes never receive carriage returns) and
// the user did not ask for --quiet:
//   rasterize [##########----------]  50%
// Redrawn only when the whole percentage changes, so updating it in a loop
// costs nothing measurable. The line is cleared when the work is done (or
// the object is destroyed, e.g. by an exception), so that a following message
// starts on a clean line.
#pragma once

#include <cstddef>
#include <string>

namespace tin::cli {

class Progress {
 public:
  Progress(std::string label, bool quiet);
  ~Progress();
  Progress(const Progress&) = delete;
  Progress& operator=(const Progress&) = delete;

  void update(std::size_t done, std::size_t total);
  void finish();
  bool visible() const { return visible_; }

 private:
  std::string label_;
  bool visible_;
  int shown_percent_ = -1;
  bool drawn_ = false;
};

}  // namespace tin::cli
