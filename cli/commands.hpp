// The subcommands of `tin`. Each returns the process exit code:
//   0 success, 1 bad input or failed output (message names file and line),
//   2 wrong usage.
#pragma once

#include <string>
#include <vector>

namespace tin::cli {

int build_command(const std::vector<std::string>& args);
extern const char* const kBuildUsage;
int experiments_command(const std::vector<std::string>& args);
int replay_command(const std::vector<std::string>& args);
extern const char* const kReplayUsage;
int session_command(const std::vector<std::string>& args);
extern const char* const kSessionUsage;

}  // namespace tin::cli
