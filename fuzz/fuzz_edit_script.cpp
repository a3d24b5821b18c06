// The edit-script parser of `tin replay` (cli/edit_script.hpp).
#include <sstream>
#include <string>

#include "edit_script.hpp"
#include "fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::istringstream in(std::string(tin::fuzz::as_text(data, size)));
  tin::fuzz::expect_result_or_parse_error([&] {
    for (const tin::cli::EditCommand& c : tin::cli::parse_edit_script(in, "fuzz.edit")) {
      tin::fuzz::require(c.line > 0, "commands know their line");
      if (c.kind == tin::cli::EditCommand::Kind::add)
        tin::fuzz::require(std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z), "finite coordinates");
      if (c.kind == tin::cli::EditCommand::Kind::undo || c.kind == tin::cli::EditCommand::Kind::redo)
        tin::fuzz::require(c.steps > 0, "positive step counts");
    }
  });
  return 0;
}
