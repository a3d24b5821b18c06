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
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw io::ParseError(path.string(), 0, "cannot read");
  return parse_edit_script(text.str(), path.string());
}

}  // namespace tin::cli
