// The only two exception types that leave tin_io. Callers (the CLI) print
// what() as is, so it is a complete, user-facing message that starts with the
// file it is about.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace tin::io {

// A bad or unreadable input. what() is exactly "PATH:LINE: REASON", or
// "PATH: REASON" when no line applies (line == 0: the file cannot be opened or
// read, or the problem concerns the file as a whole). The parts are kept so
// that callers and tests can inspect them without parsing what(). REASON never
// holds a control byte or invalid UTF-8: such bytes appear as \xNN.
struct ParseError : std::runtime_error {
  std::string path;
  std::size_t line;  // 1-based; 0 = not about a particular line
  std::string reason;

  ParseError(std::string path, std::size_t line, std::string reason);
};

// An output that could not be written: what() is "PATH: REASON". When it was
// caused by another exception (for instance one thrown by the fill function
// of write_file_atomically) that exception is nested (std::rethrow_if_nested).
struct WriteError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace tin::io
