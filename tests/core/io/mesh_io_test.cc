#include "io/mesh_io.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <fstream>

#include "geometry/mesh_check.h"
#include "support/shapes.h"
#include "support/scratch.h"

namespace cogform {
namespace {

std::string Temp(const std::string& name) { return testing::ScratchPath(name); }
void WriteText(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

TEST(MeshIo, ObjRoundTrip) {
  Mesh box = testing::MakeBox({0, 0, 0}, {1, 2, 3});
  ASSERT_TRUE(WriteObj(box, Temp("box.obj")).ok());
  auto back = ReadMesh(Temp("box.obj"));
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->triangles.size(), 12u);
  EXPECT_NEAR(SignedVolume(*back), 6, 1e-9);
}

TEST(MeshIo, BinaryStlRoundTripWeldsCorners) {
  Mesh box = testing::MakeBox({0, 0, 0}, {1, 2, 3});
  ASSERT_TRUE(WriteBinaryStl(box, Temp("box.stl")).ok());
  auto back = ReadMesh(Temp("box.stl"));
  ASSERT_TRUE(back.ok()) << back.error().message;
  EXPECT_EQ(back->vertices.size(), 8u);
  EXPECT_TRUE(CheckMesh(*back).is_valid_solid());
}

TEST(MeshIo, AsciiStlPlyAndOff) {
  WriteText(Temp("tri.stl"),
            "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n");
  auto stl = ReadMesh(Temp("tri.stl"));
  ASSERT_TRUE(stl.ok()) << stl.error().message;
  EXPECT_EQ(stl->triangles.size(), 1u);
  WriteText(Temp("quad.ply"),
            "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
            "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n");
  auto ply = ReadMesh(Temp("quad.ply"));
  ASSERT_TRUE(ply.ok()) << ply.error().message;
  EXPECT_EQ(ply->triangles.size(), 2u);
  WriteText(Temp("quad.off"), "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n");
  auto off = ReadMesh(Temp("quad.off"));
  ASSERT_TRUE(off.ok()) << off.error().message;
  EXPECT_EQ(off->triangles.size(), 2u);
}

TEST(MeshIo, OffWithColoursNormalsOrTextureIsReadAndOtherDimensionsAreNamed) {
  // CGAL writes COFF: RGBA after each vertex and each face.
  WriteText(Temp("quad.coff"),
            "COFF\n4 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n1 1 0 0 0 255 255\n0 1 0 9 9 9 255\n4 0 1 2 3 10 20 30 255\n");
  WriteText(Temp("quad_n.off"), "NOFF 4 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n1 1 0 0 0 1\n0 1 0 0 0 1\n4 0 1 2 3\n");
  WriteText(Temp("quad_st.off"), "STCNOFF\n4 1 0\n0 0 0 0 0 1 1 1 1 1 0 0\n1 0 0 0 0 1 1 1 1 1 1 0\n"
                                 "1 1 0 0 0 1 1 1 1 1 1 1\n0 1 0 0 0 1 1 1 1 1 0 1\n4 0 1 2 3\n");
  WriteText(Temp("quad_dim.off"), "nOFF 3\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n");
  for (const char* name : {"quad.coff", "quad_n.off", "quad_st.off", "quad_dim.off"}) {
    auto m = ReadMesh(Temp(name));
    ASSERT_TRUE(m.ok()) << name << ": " << m.error().message;
    EXPECT_EQ(m->triangles.size(), 2u) << name;
    EXPECT_EQ(m->vertices[2], Eigen::Vector3d(1, 1, 0)) << name;
  }
  struct Bad {
    const char* text;
    const char* says;
  } bad[] = {{"4OFF\n1 0 0\n0 0 0 1\n", "homogeneous"},
             {"nOFF 2\n1 0 0\n0 0\n", "dimension 3"},
             {"OFF BINARY\n", "binary OFF"},
             {"PLY\n", "found 'PLY'"}};
  for (const auto& b : bad) {
    WriteText(Temp("bad.off"), b.text);
    auto m = ReadMesh(Temp("bad.off"));
    ASSERT_FALSE(m.ok()) << b.text;
    EXPECT_NE(m.error().message.find(b.says), std::string::npos) << m.error().message;
    EXPECT_NE(m.error().message.find("bad.off"), std::string::npos) << m.error().message;
  }
}

TEST(MeshIo, CountsFromTheFileSizeNothingAndAHeaderAtTheEndIsNotRead) {
  // A face announcing two billion corners is an error about that line, not an allocation.
  WriteText(Temp("huge_face.off"), "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2000000000 0 1 2\n");
  auto off = ReadMesh(Temp("huge_face.off"));
  ASSERT_FALSE(off.ok());
  EXPECT_NE(off.error().message.find("huge_face.off:6"), std::string::npos) << off.error().message;
  EXPECT_NE(off.error().message.find("fewer indices"), std::string::npos) << off.error().message;
  // A PLY whose 'end_header' ends the file, with no newline: no data, said so, for both formats.
  for (const char* format : {"ascii", "binary_little_endian"}) {
    WriteText(Temp("no_data.ply"), std::string("ply\nformat ") + format +
                                       " 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nend_header");
    auto ply = ReadMesh(Temp("no_data.ply"));
    ASSERT_FALSE(ply.ok()) << format;
    EXPECT_NE(ply.error().message.find("cut short"), std::string::npos) << ply.error().message;
  }
}

// Found by tools/fuzz.sh mesh_ply (tests/fuzz/regressions/mesh_ply): an element without
// properties announcing 999999999995 items looped over them reading nothing, for minutes and
// gigabytes. Counts are now checked against the bytes left before any is read.
TEST(MeshIo, APlyCountTheFileCannotHoldIsRefusedBeforeReading) {
  WriteText(Temp("no_props.ply"), "ply\nformat ascii 1.0\nelement vertex 999999999995\nend_header\n0 0 0\n");
  auto none = ReadMesh(Temp("no_props.ply"));
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.error().message.find("element 'vertex' announces 999999999995 items but has no properties"), std::string::npos)
      << none.error().message;
  WriteText(Temp("too_many.ply"), "ply\nformat binary_little_endian 1.0\nelement vertex 1000000\nproperty float x\n"
                                  "property float y\nproperty float z\nend_header\n" + std::string(120, '\0'));
  auto many = ReadMesh(Temp("too_many.ply"));
  ASSERT_FALSE(many.ok());
  EXPECT_NE(many.error().message.find("announces 1000000 items, more than the 120 bytes after the header can hold"),
            std::string::npos)
      << many.error().message;
  // Found by the same fuzzer under UBSan: a list whose length or indices are floats (NaN there,
  // a fraction here; converting NaN to int was undefined).
  WriteText(Temp("nan_list.ply"), "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                  "property float z\nelement face 1\nproperty list float float vertex_indices\nend_header\n"
                                  "0 0 0\n1 0 0\n0 1 0\n2.5 0 1 2\n");
  auto nan_list = ReadMesh(Temp("nan_list.ply"));
  ASSERT_FALSE(nan_list.ok());
  EXPECT_NE(nan_list.error().message.find("is not a count the file can hold"), std::string::npos) << nan_list.error().message;
  WriteText(Temp("nan_index.ply"), "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                                   "property float z\nelement face 1\nproperty list uchar float vertex_indices\nend_header\n"
                                   "0 0 0\n1 0 0\n0 1 0\n3 0 1.5 2\n");
  auto nan_index = ReadMesh(Temp("nan_index.ply"));
  ASSERT_FALSE(nan_index.ok());
  EXPECT_NE(nan_index.error().message.find("the index 1.500000 is not a whole number"), std::string::npos)
      << nan_index.error().message;
  WriteText(Temp("negative.ply"), "ply\nformat ascii 1.0\nelement vertex -4\nproperty float x\nend_header\n");
  auto negative = ReadMesh(Temp("negative.ply"));
  ASSERT_FALSE(negative.ok());
  EXPECT_NE(negative.error().message.find("negative count"), std::string::npos) << negative.error().message;
}

TEST(MeshIo, BinaryPly) {
  std::string header =
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  std::string body;
  float v[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  body.append(reinterpret_cast<char*>(v), sizeof v);
  unsigned char n = 3;
  int32_t idx[3] = {0, 1, 2};
  body.push_back(static_cast<char>(n));
  body.append(reinterpret_cast<char*>(idx), sizeof idx);
  WriteText(Temp("tri.ply"), header + body);
  auto ply = ReadMesh(Temp("tri.ply"));
  ASSERT_TRUE(ply.ok()) << ply.error().message;
  EXPECT_EQ(ply->triangles.size(), 1u);
  WriteText(Temp("cut.ply"), header + body.substr(0, 20));
  auto cut = ReadMesh(Temp("cut.ply"));
  ASSERT_FALSE(cut.ok());
  EXPECT_NE(cut.error().message.find("cut short"), std::string::npos) << cut.error().message;
}

TEST(MeshIo, BinaryStlCutShortIsAClearError) {
  Mesh box = testing::MakeBox({0, 0, 0}, {1, 1, 1});
  ASSERT_TRUE(WriteBinaryStl(box, Temp("full.stl")).ok());
  std::ifstream in(Temp("full.stl"), std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  WriteText(Temp("short.stl"), bytes.substr(0, bytes.size() - 30));
  auto r = ReadMesh(Temp("short.stl"));
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("cut short"), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("short.stl"), std::string::npos);
}

TEST(MeshIo, BadInputsNameTheFileAndLine) {
  WriteText(Temp("empty.obj"), "# nothing here\n");
  auto empty = ReadMesh(Temp("empty.obj"));
  ASSERT_FALSE(empty.ok());
  EXPECT_NE(empty.error().message.find("no triangles"), std::string::npos);

  WriteText(Temp("nan.obj"), "v 0 0 0\nv 1 0 0\nv nan 1 0\nf 1 2 3\n");
  auto nan = ReadMesh(Temp("nan.obj"));
  ASSERT_FALSE(nan.ok());
  EXPECT_NE(nan.error().message.find("nan.obj:3"), std::string::npos) << nan.error().message;

  WriteText(Temp("dangling.obj"), "v 0 0 0\nv 1 0 0\nf 1 2 7\n");
  auto dangling = ReadMesh(Temp("dangling.obj"));
  ASSERT_FALSE(dangling.ok());
  EXPECT_NE(dangling.error().message.find("dangling.obj:3"), std::string::npos) << dangling.error().message;

  EXPECT_FALSE(ReadMesh(Temp("does_not_exist.obj")).ok());
  WriteText(Temp("model.xyz"), "1 2 3\n");
  auto unknown = ReadMesh(Temp("model.xyz"));
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.error().message.find("unknown mesh format"), std::string::npos);
}

}  // namespace
}  // namespace cogform
