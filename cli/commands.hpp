// The subcommands of `tin`. Each returns the process exit code:
//   0 success, 1 bad input or failed output (message names file and line),
//   2 wrong usage, 3 `tin verify`: the TIN is not the Delaunay triangulation.
#pragma once

#include <string>
#include <vector>

namespace tin::cli {

int build_command(const std::vector<std::string>& args);
extern const char* const kBuildUsage;
int experiments_command(const std::vector<std::string>& args);
int replay_command(const std::vector<std::string>& args);
extern const char* const kReplayUsage;
int convert_command(const std::vector<std::string>& args);
extern const char* const kConvertUsage;
int info_command(const std::vector<std::string>& args);
extern const char* const kInfoUsage;
int verify_command(const std::vector<std::string>& args);
extern const char* const kVerifyUsage;
int rasterize_command(const std::vector<std::string>& args);
extern const char* const kRasterizeUsage;
int session_command(const std::vector<std::string>& args);
extern const char* const kSessionUsage;

}  // namespace tin::cli
