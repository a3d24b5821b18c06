// The mesh readers (mesh_reader.hpp). Built once per format, OFF, PLY and
// OBJ, with TIN_FUZZ_MESH_FORMAT naming it, so each has its own corpus.
#include "fuzz_target.hpp"
#include "tin_io/mesh_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = tin::fuzz::as_text(data, size);
  tin::fuzz::expect_result_or_parse_error([&] {
    const tin::io::Mesh mesh = tin::io::parse_mesh(text, tin::io::MeshFormat::TIN_FUZZ_MESH_FORMAT, "fuzz.mesh");
    for (const auto& triangle : mesh.triangles)
      for (const std::uint32_t v : triangle) tin::fuzz::require(v < mesh.vertices.size(), "faces name existing vertices");
  });
  return 0;
}
