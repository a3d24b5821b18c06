#include "edit_script.hpp"

#include "tin_io/errors.hpp"
#include "tin_io/whole_file.hpp"

namespace tin::cli {

std::vector<EditCommand> parse_edit_script(std::string_view text, const std::string& name_for_errors) {
  try {
    return editing::parse_edit_script(text);
  } catch (const editing::EditScriptError& e) {
    throw io::ParseError(name_for_errors, e.line, e.reason);
  }
}

std::vector<EditCommand> read_edit_script(const std::filesystem::path& path) {
  return parse_edit_script(io::read_whole_file(path), path.string());
}

}  // namespace tin::cli
