// The surface's files: PLY and OBJ read back to the same mesh, to the last bit of every coordinate, and the
// SVG view is well-formed XML with one polygon per triangle and its labels.
#include "output/mesh_files.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace {

using frontier::SurfaceMesh;
using Vec3 = Eigen::Vector3d;

// A tiny PLY / OBJ reader: the counts from the header (PLY) or the line kinds (OBJ), then every vertex and
// face, checked against the mesh.
void expect_ply_reads_back(const std::string& text, const SurfaceMesh& m) {
  std::istringstream in(text);
  std::string line, word;
  size_t nv = 0, nf = 0;
  bool comment = false;
  std::getline(in, line);
  ASSERT_EQ(line, "ply");
  while (std::getline(in, line) && line != "end_header") {
    std::istringstream l(line);
    l >> word;
    if (word == "comment") comment = true;
    if (word == "element") {
      std::string kind;
      size_t count = 0;
      l >> kind >> count;
      (kind == "vertex" ? nv : nf) = count;
    }
  }
  EXPECT_TRUE(comment);
  ASSERT_EQ(nv, m.vertices.size());
  ASSERT_EQ(nf, m.triangles.size());
  for (size_t k = 0; k < nv; ++k) {
    Vec3 v;
    in >> v.x() >> v.y() >> v.z();
    ASSERT_TRUE(in);
    EXPECT_EQ(v, m.vertices[k]);  // 17 significant digits read back exactly
  }
  for (size_t k = 0; k < nf; ++k) {
    int three = 0;
    std::array<int, 3> t{};
    in >> three >> t[0] >> t[1] >> t[2];
    ASSERT_TRUE(in);
    EXPECT_EQ(three, 3);
    EXPECT_EQ(t, m.triangles[k]);
  }
  in >> word;
  EXPECT_FALSE(in);  // nothing after the faces
}

void expect_obj_reads_back(const std::string& text, const SurfaceMesh& m) {
  std::istringstream in(text);
  std::string line;
  std::vector<Vec3> v;
  std::vector<std::array<int, 3>> f;
  while (std::getline(in, line)) {
    std::istringstream l(line);
    std::string kind;
    l >> kind;
    if (kind == "v") {
      Vec3 p;
      l >> p.x() >> p.y() >> p.z();
      v.push_back(p);
    } else if (kind == "f") {
      std::array<int, 3> t{};
      l >> t[0] >> t[1] >> t[2];
      for (int& i : t) --i;
      f.push_back(t);
    } else {
      EXPECT_EQ(kind, "#");
    }
  }
  EXPECT_EQ(v, m.vertices);
  EXPECT_EQ(f, m.triangles);
}

// Well-formedness of the SVG: one root, tags balanced, every element closed; counts elements by name.
int count_balanced(const std::string& svg, const std::string& name, bool& balanced) {
  std::vector<std::string> stack;
  int count = 0;
  balanced = true;
  for (size_t i = svg.find('<'); i != std::string::npos; i = svg.find('<', i + 1)) {
    const size_t end = svg.find('>', i);
    if (end == std::string::npos) return balanced = false, count;
    const std::string tag = svg.substr(i + 1, end - i - 1);
    if (tag[0] == '?' || tag[0] == '!') continue;
    if (tag[0] == '/') {
      if (stack.empty() || stack.back() != tag.substr(1)) balanced = false;
      if (!stack.empty()) stack.pop_back();
      continue;
    }
    const std::string element = tag.substr(0, tag.find_first_of(" \n/"));
    if (element == name) ++count;
    if (tag.back() != '/') stack.push_back(element);
  }
  if (!stack.empty()) balanced = false;
  return count;
}

// An octahedron with coordinates that no short decimal writes exactly, and a sheet of two triangles inside.
SurfaceMesh octahedron() {
  SurfaceMesh m;
  const double a = 1.0 / 3, b = std::sqrt(2.0);
  m.vertices = {Vec3(a, 0, 0),  Vec3(-a, 0, 0),   Vec3(0, b, 0),
                Vec3(0, -b, 0), Vec3(0, 0, M_PI), Vec3(0, 0, -M_PI)};
  m.triangles = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  return m;
}

SurfaceMesh sheet() {
  SurfaceMesh m;
  m.vertices = {Vec3(-0.1, -0.1, 0), Vec3(0.1, -0.1, 0), Vec3(0.1, 0.1, 0.5), Vec3(-0.1, 0.1, 0.5)};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  return m;
}

TEST(MeshFiles, PlyAndObjReadBackToTheSameMesh) {
  const SurfaceMesh outer = octahedron();
  expect_ply_reads_back(frontier::output::to_ply(outer), outer);
  expect_obj_reads_back(frontier::output::to_obj(outer), outer);
}

TEST(MeshFiles, SvgHasOnePolygonPerTriangleAndItsLabels) {
  const SurfaceMesh outer = octahedron(), interior = sheet();
  frontier::output::SvgView view;
  view.title = "octahedron & sheet";
  const std::string svg = frontier::output::surface_svg(outer, interior, view);
  bool balanced = false;
  EXPECT_EQ(count_balanced(svg, "polygon", balanced),
            static_cast<int>(outer.triangles.size() + interior.triangles.size()));
  EXPECT_TRUE(balanced);
  EXPECT_EQ(count_balanced(svg, "svg", balanced), 1);
  EXPECT_EQ(count_balanced(svg, "text", balanced), 4);  // the title and three axis labels
  EXPECT_NE(svg.find("&amp;"), std::string::npos);
  EXPECT_NE(svg.find(">z ["), std::string::npos);
}

}  // namespace
