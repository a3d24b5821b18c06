// The fuzz targets as plain programs: every file under the given directories
// (or the given files) is fed once to LLVMFuzzerTestOneInput. CTest runs
// them over fuzz/corpus/<target>/ with any compiler, so an input that once
// crashed a reader keeps being tried.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

void run_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size());
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t files = 0;
  for (int k = 1; k < argc; ++k) {
    const std::filesystem::path root = argv[k];
    if (!std::filesystem::exists(root)) {
      std::fprintf(stderr, "%s: no such file or directory\n", argv[k]);
      return 1;
    }
    if (!std::filesystem::is_directory(root)) {
      std::fprintf(stderr, "%s\n", root.c_str());
      run_file(root);
      ++files;
      continue;
    }
    std::vector<std::filesystem::path> paths;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(root))
      if (entry.is_regular_file()) paths.push_back(entry.path());
    std::sort(paths.begin(), paths.end());  // the same order on every run
    for (const auto& path : paths) {
      run_file(path);
      ++files;
    }
  }
  if (files == 0) {
    std::fprintf(stderr, "no corpus files given\n");
    return 1;
  }
  std::printf("%zu inputs, no failure\n", files);
  return 0;
}
