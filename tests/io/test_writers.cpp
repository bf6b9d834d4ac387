// PLY point clouds and meshes (parsed back here, checked against a naive count), EXR special
// values, JSON/CSV files and the CLI option helpers.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

#include "core/errors.h"
#include "io/cli_options.h"
#include "io/image_io.h"
#include "io/ply_writer.h"
#include "io/table_io.h"
#include "test_util.h"

using namespace t3d;
namespace fs = std::filesystem;

namespace {

struct Ply {
  std::size_t vertices = 0, faces = 0;
  bool color = false;
  std::vector<std::array<float, 3>> xyz;
  std::vector<std::array<int, 3>> rgb;
  std::vector<std::array<int, 3>> tri;
};

// A minimal ASCII PLY reader, independent of the writer.
Ply parse_ascii_ply(const fs::path& p) {
  std::istringstream in(test::read_bytes(p));
  Ply ply;
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "ply");
  while (std::getline(in, line) && line != "end_header") {
    std::istringstream s(line);
    std::string a, b, c;
    s >> a >> b >> c;
    if (a == "element" && b == "vertex") ply.vertices = std::stoul(c);
    if (a == "element" && b == "face") ply.faces = std::stoul(c);
    if (a == "property" && c == "red") ply.color = true;
  }
  for (std::size_t i = 0; i < ply.vertices; ++i) {
    std::array<float, 3> v;
    in >> v[0] >> v[1] >> v[2];
    ply.xyz.push_back(v);
    if (ply.color) {
      std::array<int, 3> c;
      in >> c[0] >> c[1] >> c[2];
      ply.rgb.push_back(c);
    }
  }
  for (std::size_t i = 0; i < ply.faces; ++i) {
    int n;
    std::array<int, 3> t;
    in >> n >> t[0] >> t[1] >> t[2];
    EXPECT_EQ(n, 3);
    ply.tri.push_back(t);
  }
  EXPECT_TRUE(bool(in)) << "PLY body shorter than its header says";
  return ply;
}

// A plane z = 1 m with a step to z = 2 m for x >= step_x, and a hole at (2, 1).
Image<Vec3f> step_scene(int w, int h, int step_x) {
  Image<Vec3f> pts(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) pts(x, y) = {float(x), float(y), x >= step_x ? 2.f : 1.f};
  pts(2, 1) = {0, 0, 0};
  return pts;
}

}  // namespace

TEST(Ply, PointCloudHasValidPointsAndColours) {
  test::TempDir tmp;
  Image<Vec3f> pts = step_scene(5, 4, 3);
  pts(4, 3).x = std::numeric_limits<float>::quiet_NaN();
  Image<Rgb8> col(5, 4);
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 5; ++x) col(x, y) = {std::uint8_t(x), std::uint8_t(y), 7};
  io::PlyOptions o;
  o.ascii = true;
  EXPECT_EQ(io::write_ply_points(tmp / "c.ply", pts, &col, o), 18u);
  const Ply ply = parse_ascii_ply(tmp / "c.ply");
  ASSERT_EQ(ply.vertices, 18u);
  ASSERT_TRUE(ply.color);
  // Points in pixel order with their own colour (x, y encoded in r, g).
  for (std::size_t i = 0; i < ply.vertices; ++i) {
    EXPECT_EQ(ply.rgb[i][0], int(ply.xyz[i][0]));
    EXPECT_EQ(ply.rgb[i][1], int(ply.xyz[i][1]));
  }
  EXPECT_THROW(io::write_ply_points(tmp / "c.ply", pts, &col, o), UsageError);  // exists, no force
  // Binary: header + 18 * (12 + 3) bytes.
  io::PlyOptions b;
  io::write_ply_points(tmp / "b.ply", pts, &col, b);
  const std::string bytes = test::read_bytes(tmp / "b.ply");
  const std::size_t body = bytes.size() - (bytes.find("end_header\n") + 11);
  EXPECT_EQ(body, 18u * 15u);
}

TEST(Ply, MeshCutsDepthJumpsAndHoles) {
  test::TempDir tmp;
  const int w = 6, h = 4, step = 3;
  const Image<Vec3f> pts = step_scene(w, h, step);
  io::PlyOptions o;
  o.ascii = true;
  io::MeshOptions m;
  m.max_jump_m = 0.5f;
  const io::MeshStats s = io::write_ply_mesh(tmp / "m.ply", pts, nullptr, m, o);
  // Naive count: cells not straddling the step (x+1 != step) give 2 triangles, minus those
  // touching the hole (2,1): its cells are (1,0),(2,0),(1,1),(2,1); in (1,0) and (2,1)... count directly.
  auto valid = [&](int x, int y) { return !(x == 2 && y == 1); };
  auto z = [&](int x) { return x >= step ? 2.f : 1.f; };
  std::size_t want = 0;
  for (int y = 0; y + 1 < h; ++y)
    for (int x = 0; x + 1 < w; ++x) {
      const int t1[3][2] = {{x, y}, {x, y + 1}, {x + 1, y}}, t2[3][2] = {{x + 1, y}, {x, y + 1}, {x + 1, y + 1}};
      for (auto* t : {t1, t2}) {
        bool ok = true;
        for (int k = 0; k < 3; ++k) ok = ok && valid(t[k][0], t[k][1]);
        for (int k = 0; k < 3; ++k) ok = ok && std::fabs(z(t[k][0]) - z(t[(k + 1) % 3][0])) <= 0.5f;
        want += ok;
      }
    }
  EXPECT_EQ(s.triangles, want);
  const Ply ply = parse_ascii_ply(tmp / "m.ply");
  ASSERT_EQ(ply.faces, want);
  EXPECT_EQ(ply.vertices, s.vertices);
  for (const auto& t : ply.tri) {
    // No triangle spans the step; every triangle faces the camera: normal z < 0.
    const auto &a = ply.xyz[t[0]], &b = ply.xyz[t[1]], &c = ply.xyz[t[2]];
    EXPECT_EQ(a[2], b[2]);
    EXPECT_EQ(b[2], c[2]);
    const float ux = b[0] - a[0], uy = b[1] - a[1], vx = c[0] - a[0], vy = c[1] - a[1];
    EXPECT_LT(ux * vy - uy * vx, 0.f);
  }
  // A large threshold keeps the step's triangles too.
  m.max_jump_m = 2.f;
  EXPECT_GT(io::write_ply_mesh(tmp / "m2.ply", pts, nullptr, m, o).triangles, want);
}

TEST(Exr, RoundTripKeepsSpecialValues) {
  test::TempDir tmp;
  Image<float> im(5, 3);
  for (std::size_t i = 0; i < im.size(); ++i) im.data()[i] = 0.001f * float(i * i) + 0.3f;
  im.data()[0] = 0.f;
  im.data()[1] = std::numeric_limits<float>::quiet_NaN();
  im.data()[2] = std::numeric_limits<float>::infinity();
  im.data()[3] = 1e-30f;
  io::write_exr(tmp / "d.exr", im);
  const Image<float> back = io::read_exr(tmp / "d.exr");
  ASSERT_EQ(back.width(), 5);
  ASSERT_EQ(back.height(), 3);
  EXPECT_TRUE(std::isnan(back.data()[1]));
  for (std::size_t i = 0; i < im.size(); ++i)
    if (i != 1) {
      EXPECT_EQ(back.data()[i], im.data()[i]) << i;
    }
  test::write_bytes(tmp / "bad.exr", test::read_bytes(tmp / "d.exr").substr(0, 40));
  EXPECT_THROW(io::read_exr(tmp / "bad.exr"), InputError);
}

TEST(Tables, JsonAndCsv) {
  test::TempDir tmp;
  io::write_json(tmp / "r.json", {{"a", 1.5}, {"nan", std::nan("")}, {"s", "x"}}, false);
  const auto j = io::read_json(tmp / "r.json");
  EXPECT_EQ(j["a"], 1.5);
  EXPECT_TRUE(j["nan"].is_null());
  EXPECT_THROW(io::write_json(tmp / "r.json", {}, false), UsageError);
  {
    io::CsvWriter csv(tmp / "t.csv", {"frame", "rmse_m", "note"}, false);
    csv.row() << 0 << 0.125 << "plain";
    csv.row() << 1 << std::nan("") << "with, comma \"q\"";
    EXPECT_FALSE(fs::exists(tmp / "t.csv"));  // atomic: not there before commit
    csv.commit();
  }
  EXPECT_EQ(test::read_bytes(tmp / "t.csv"),
            "frame,rmse_m,note\n0,0.125,plain\n1,nan,\"with, comma \"\"q\"\"\"\n");
  {
    io::CsvWriter csv(tmp / "u.csv", {"a"}, false);
    csv.row() << 1;
  }  // not committed
  EXPECT_FALSE(fs::exists(tmp / "u.csv"));
  EXPECT_THROW(io::read_json(tmp / "t.csv"), InputError);
}

TEST(CliOptions, IntrinsicsAndParams) {
  const Intrinsics k = io::parse_intrinsics("525,526.5, 319.5 239.5");
  EXPECT_EQ(k.fx, 525.f);
  EXPECT_EQ(k.fy, 526.5f);
  EXPECT_EQ(k.cx, 319.5f);
  EXPECT_EQ(k.cy, 239.5f);
  for (const char* bad : {"", "1,2,3", "1,2,3,4,5", "0,1,2,3", "1,-1,2,3", "nan,1,2,3", "1,inf,2,3", "a,b,c,d"})
    EXPECT_THROW(io::parse_intrinsics(bad), UsageError) << bad;
  const auto p = io::parse_params({"sigma=0.5", "name=a=b"});
  EXPECT_EQ(p.at("name"), "a=b");
  EXPECT_EQ(io::param_number(p, "sigma", 1.0), 0.5);
  EXPECT_EQ(io::param_number(p, "absent", 2.0), 2.0);
  EXPECT_THROW(io::param_number(p, "name", 0), UsageError);
  EXPECT_THROW(io::parse_params({"novalue"}), UsageError);
  EXPECT_THROW(io::parse_params({"a=1", "a=2"}), UsageError);
  EXPECT_EQ(io::split_unique_list("temporal,,bgsub", "--methods"), (std::vector<std::string>{"temporal", "bgsub"}));
  try {
    io::split_unique_list("bgsub,temporal,bgsub", "--methods");
    ADD_FAILURE() << "a repeated method was accepted";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("--methods lists 'bgsub' twice"), std::string::npos) << e.what();
  }
  io::InputOptions in;
  in.first = 2;
  in.last = 4;
  EXPECT_EQ(in.range(10), std::make_pair(2, 5));
  EXPECT_EQ(in.range(4), std::make_pair(2, 4));
  EXPECT_THROW(in.range(2), UsageError);
}
