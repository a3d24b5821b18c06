// What the mesh tests share: coordinates and meshes that stress exact round
// trips, the bit-for-bit comparison of two meshes, a file's bytes, and the
// message of the WriteError a call throws.
#pragma once

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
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

namespace tin::io::testing {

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
      ASSERT_EQ(std::bit_cast<std::uint64_t>(a.vertices[i][k]), std::bit_cast<std::uint64_t>(b.vertices[i][k]))
          << "vertex " << i << " axis " << k << ": " << format_double(a.vertices[i][k]) << " vs "
          << format_double(b.vertices[i][k]);
  EXPECT_EQ(a.triangles, b.triangles);
}

inline std::string read_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

// The what() of the WriteError that f() throws, or "<no exception>" /
// "<other exception>".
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

}  // namespace tin::io::testing
