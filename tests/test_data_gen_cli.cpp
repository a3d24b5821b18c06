// tin-datagen as a user runs it: exit status 0 on success, 2 for bad
// arguments (with a message on stderr), 1 when the file cannot be written.
#include <gtest/gtest.h>
#include <sys/wait.h>  // WEXITSTATUS: the tests run the real executable through a POSIX shell.

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "tin_datagen/generators.hpp"

namespace tin::datagen {
namespace {

namespace fs = std::filesystem;

class CliTest : public testing::Test {
 protected:
  void SetUp() override {
    std::random_device device;
    directory_ = fs::temp_directory_path() / ("tin_datagen_cli_" + std::to_string(device()));
    fs::create_directories(directory_);
  }
  void TearDown() override { fs::remove_all(directory_); }

  // Runs tin-datagen with the arguments (shell words) and returns its exit status.
  int run(const std::string& arguments) {
    const std::string command = std::string("'") + TIN_DATAGEN_EXECUTABLE + "' " + arguments + " >'" +
                                (directory_ / "stdout").string() + "' 2>'" + (directory_ / "stderr").string() + "'";
    const int status = std::system(command.c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }

  std::string read(const fs::path& path) const {
    std::ifstream in(path);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  std::string out() const { return read(directory_ / "stdout"); }
  std::string err() const { return read(directory_ / "stderr"); }
  std::string file(const std::string& name) const { return (directory_ / name).string(); }

  void expect_usage_error(const std::string& arguments, const std::string& message_part) {
    EXPECT_EQ(run(arguments), 2) << arguments;
    EXPECT_NE(err().find(message_part), std::string::npos) << arguments << "\nstderr: " << err();
    EXPECT_FALSE(fs::exists(directory_ / "out.xyz")) << arguments;
  }

  fs::path directory_;
};

TEST_F(CliTest, HelpAndListSucceed) {
  EXPECT_EQ(run("--help"), 0);
  EXPECT_NE(out().find("Usage: tin-datagen WORKLOAD -n N"), std::string::npos);
  EXPECT_EQ(run("-h"), 0);
  EXPECT_EQ(run("--list"), 0);
  for (const WorkloadInfo& info : workload_catalog()) {
    EXPECT_NE(out().find("  " + std::string(info.name) + " "), std::string::npos) << info.name;
  }
}

TEST_F(CliTest, WritesTheWorkloadWithItsHeader) {
  ASSERT_EQ(run("uniform -n 100 --seed 3 -o '" + file("out.xyz") + "'"), 0) << err();
  EXPECT_TRUE(err().empty());
  std::istringstream text(read(file("out.xyz")));
  std::string line;
  std::getline(text, line);
  EXPECT_EQ(line, "# tin-datagen uniform n=100 seed=3");

  GeneratorOptions options;
  options.point_count = 100;
  options.seed = 3;
  std::vector<Point3> read_back;
  while (std::getline(text, line)) {
    Point3 p;
    std::istringstream(line) >> p.x >> p.y >> p.z;
    read_back.push_back(p);
  }
  const std::vector<Point3> expected = generate_points(options);
  ASSERT_EQ(read_back.size(), expected.size());
  // istream parsing is not guaranteed to round exactly, so compare closely here;
  // the exact round trip is test_data_gen_point_file's business.
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_NEAR(read_back[i].x, expected[i].x, 1e-15);
}

TEST_F(CliTest, AcceptsEveryWorkloadAndItsOptions) {
  for (const WorkloadInfo& info : workload_catalog()) {
    std::string arguments = std::string(info.name) + " -n 50 -o '" + file("out.xyz") + "'";
    if (info.uses(Parameter::random_prefix)) arguments += " --random-prefix 20";
    if (info.uses(Parameter::spacing)) arguments += " --spacing 2.5";
    if (info.uses(Parameter::jitter)) arguments += " --jitter=0.2";
    if (info.uses(Parameter::relief)) arguments += " --relief 0.3";
    if (info.uses(Parameter::clusters)) arguments += " --clusters 4";
    ASSERT_EQ(run(arguments), 0) << arguments << "\n" << err();
    const std::string text = read(file("out.xyz"));
    EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 51) << info.name;
  }
  std::istringstream text(read(file("out.xyz")));
  std::string header;
  std::getline(text, header);
  EXPECT_EQ(header, "# tin-datagen lonlat-polar n=50 seed=1 relief=0.3");  // The last workload of the catalogue.
}

TEST_F(CliTest, BadArgumentsExitWithTwo) {
  const std::string out = " -o '" + file("out.xyz") + "'";
  expect_usage_error("", "no workload");
  expect_usage_error("-n 10" + out, "no workload");
  expect_usage_error("mountains -n 10" + out, "unknown workload 'mountains'");
  expect_usage_error("uniform" + out, "-n");
  expect_usage_error("uniform -n 10", "-o");
  expect_usage_error("uniform -n ten" + out, "non-negative integer");
  expect_usage_error("uniform -n -5" + out, "non-negative integer");
  expect_usage_error("uniform -n 10 -n 11" + out, "given twice");
  expect_usage_error("uniform -n 10" + out + " --seed", "needs a value");
  expect_usage_error("uniform -n 10 --colour red" + out, "unknown option '--colour'");
  expect_usage_error("uniform extra -n 10" + out, "unexpected argument 'extra'");
  expect_usage_error("uniform -n 10 --random-prefix 3" + out, "does not apply");
  expect_usage_error("partial -n 10" + out, "--random-prefix");
  expect_usage_error("partial -n 10 --random-prefix 11" + out, "exceeds");
  expect_usage_error("jittered-grid -n 10 --jitter 0.5" + out, "jitter");
  expect_usage_error("grid -n 10 --spacing inf" + out, "finite");
  expect_usage_error("clustered -n 10 --clusters 0" + out, "cluster");
  expect_usage_error("uniform -n 10 --list=yes" + out, "takes no value");
}

TEST_F(CliTest, UnwritableOutputExitsWithOne) {
  EXPECT_EQ(run("uniform -n 10 -o '" + file("missing/out.xyz") + "'"), 1);
  EXPECT_NE(err().find("cannot create"), std::string::npos) << err();

  fs::create_directories(directory_ / "occupied" / "child");
  EXPECT_EQ(run("uniform -n 10 -o '" + file("occupied") + "'"), 1);
  EXPECT_NE(err().find("cannot rename"), std::string::npos) << err();
}

}  // namespace
}  // namespace tin::datagen
