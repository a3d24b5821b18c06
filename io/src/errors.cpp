#include "tin_io/errors.hpp"

#include <utility>

#include "text_scan.hpp"

namespace tin::io {
namespace {

std::string compose(const std::string& path, std::size_t line, const std::string& reason) {
  std::string message = path;
  if (line != 0) {
    message += ':';
    message += std::to_string(line);
  }
  message += ": ";
  message += reason;
  return message;
}

}  // namespace

// The base is initialised before the members, so the arguments are read there
// before they are moved from. The reason passes through printable() here, once
// for every reader: text that quote() already escaped is plain ASCII and
// passes unchanged, and a reader that forgot to quote cannot put raw bytes of
// a binary file on the user's terminal.
ParseError::ParseError(std::string path_, std::size_t line_, std::string reason_)
    : std::runtime_error(compose(path_, line_, detail::printable(reason_))),
      path(std::move(path_)),
      line(line_),
      reason(detail::printable(reason_)) {}

}  // namespace tin::io
