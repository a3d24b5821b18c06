// The edit-script parser (tin_editing/edit_script.hpp), as `tin replay` and
// the VTK filter's edit script property use it.
#include <cmath>
#include <string>

#include "edit_script.hpp"
#include "fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  tin::fuzz::expect_result_or_parse_error([&] {
    for (const tin::cli::EditCommand& c : tin::cli::parse_edit_script(tin::fuzz::as_text(data, size), "fuzz.edit")) {
      tin::fuzz::require(c.line > 0, "commands know their line");
      if (c.kind == tin::cli::EditCommand::Kind::add || c.kind == tin::cli::EditCommand::Kind::move)
        tin::fuzz::require(std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z), "finite coordinates");
      if (c.kind == tin::cli::EditCommand::Kind::undo || c.kind == tin::cli::EditCommand::Kind::redo)
        tin::fuzz::require(c.steps > 0, "positive step counts");
    }
  });
  return 0;
}
