// Helpers shared by the io tests: a scratch directory, whole-file text, the
// message of the exception a call throws, and meshes whose coordinates stress
// exact round trips.
#pragma once

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <bit>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "tin_io/errors.hpp"
#include "tin_io/mesh.hpp"
#include "tin_io/number_format.hpp"

namespace io_fixtures {

namespace fs = std::filesystem;
using namespace tin::io;

// A fresh directory under the system temp directory, removed afterwards.
class TempDir {
 public:
  TempDir() {
    static std::atomic<int> counter{0};
    path_ = fs::temp_directory_path() /
            ("tin_io_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }
  fs::path operator/(const std::string& name) const { return path_ / name; }

  // Names of all entries, sorted: used to prove no temporary is left behind.
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(path_)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }

 private:
  fs::path path_;
};

inline void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  ASSERT_TRUE(out.good());
}

inline std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

template <class F>
std::string parse_error_of(F&& f) {
  try {
    f();
  } catch (const ParseError& e) {
    return e.what();
  } catch (...) {
    return "<other exception>";
  }
  return "<no exception>";
}

template <class F>
std::string write_error_of(F&& f) {
  try {
    f();
  } catch (const WriteError& e) {
    return e.what();
  } catch (...) {
    return "<other exception>";
  }
  return "<no exception>";
}

inline std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v); }

// Coordinates that stress shortest round-trip formatting.
inline std::vector<double> tricky_doubles() {
  using L = std::numeric_limits<double>;
  std::vector<double> v = {0.0,
                           -0.0,
                           0.1,
                           -0.1,
                           1.0 / 3.0,
                           2.0 / 3.0,
                           0.1 + 0.2,
                           1e-300,
                           -1e-300,
                           1e300,
                           -1e300,
                           L::denorm_min(),
                           -L::denorm_min(),
                           2.2250738585072009e-308,  // largest subnormal
                           L::min(),
                           L::max(),
                           L::lowest(),
                           L::epsilon(),
                           std::nextafter(1.0, 2.0),
                           9007199254740993.0,
                           1.2345678901234567e-5,  // 17 significant digits
                           9.8765432109876543e+21,
                           123456789.12345678,
                           500000.12345678901,
                           4649776.9876543212,
                           -8848.8600000000006};
  std::mt19937_64 rng(12345);
  // Arbitrary bit patterns: every exponent, including subnormals.
  while (v.size() < 400) {
    const double d = std::bit_cast<double>(rng());
    if (std::isfinite(d)) v.push_back(d);
  }
  // Subnormals specifically.
  for (int i = 0; i < 100; ++i)
    v.push_back(std::bit_cast<double>((rng() & 0x000F'FFFF'FFFF'FFFFull) | (rng() & 0x8000'0000'0000'0000ull)));
  // Realistic terrain coordinates.
  std::uniform_real_distribution<double> east(300000.0, 700000.0), elev(-400.0, 8848.0);
  for (int i = 0; i < 300; ++i) v.push_back(i % 2 ? east(rng) : elev(rng));
  return v;
}

inline Mesh tricky_mesh() {
  const auto values = tricky_doubles();
  Mesh mesh;
  for (std::size_t i = 0; i + 2 < values.size(); i += 3) mesh.vertices.push_back({values[i], values[i + 1], values[i + 2]});
  // Every value in every axis position.
  for (std::size_t i = 0; i + 2 < values.size(); i += 3) mesh.vertices.push_back({values[i + 1], values[i + 2], values[i]});
  for (std::size_t i = 0; i + 2 < values.size(); i += 3) mesh.vertices.push_back({values[i + 2], values[i], values[i + 1]});
  std::mt19937 rng(99);
  std::uniform_int_distribution<std::uint32_t> pick(0, static_cast<std::uint32_t>(mesh.vertices.size() - 1));
  for (int t = 0; t < 500; ++t) mesh.triangles.push_back({pick(rng), pick(rng), pick(rng)});
  mesh.triangles.push_back({0, 1, static_cast<std::uint32_t>(mesh.vertices.size() - 1)});
  return mesh;
}

inline void expect_bit_identical(const Mesh& a, const Mesh& b) {
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  ASSERT_EQ(a.triangles.size(), b.triangles.size());
  for (std::size_t i = 0; i < a.vertices.size(); ++i)
    for (int k = 0; k < 3; ++k)
      ASSERT_EQ(bits(a.vertices[i][k]), bits(b.vertices[i][k]))
          << "vertex " << i << " axis " << k << ": " << format_double(a.vertices[i][k]) << " vs "
          << format_double(b.vertices[i][k]);
  EXPECT_EQ(a.triangles, b.triangles);
}

}  // namespace io_fixtures
