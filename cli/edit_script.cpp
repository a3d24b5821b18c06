#include "edit_script.hpp"

#include <fstream>
#include <sstream>

#include "tin_io/errors.hpp"

namespace tin::cli {

std::vector<EditCommand> parse_edit_script(std::string_view text, const std::string& name_for_errors) {
  try {
    return editing::parse_edit_script(text);
  } catch (const editing::EditScriptError& e) {
    throw io::ParseError(name_for_errors, e.line, e.reason);
  }
}

std::vector<EditCommand> read_edit_script(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw io::ParseError(path.string(), 0, "cannot open");
  // Read whole, in one piece of the file's size (a stream copied into a
  // string stream would copy it twice more).
  std::string text;
  std::error_code error;
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  if (!error) text.resize(static_cast<std::size_t>(size));
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (in.bad()) throw io::ParseError(path.string(), 0, "cannot read");
  // A file that grew since its size was taken (or one with no size, a pipe)
  // is read to its end.
  if (in) {
    std::ostringstream rest;
    rest << in.rdbuf();
    text += rest.str();
    if (in.bad()) throw io::ParseError(path.string(), 0, "cannot read");
  }
  return parse_edit_script(text, path.string());
}

}  // namespace tin::cli
