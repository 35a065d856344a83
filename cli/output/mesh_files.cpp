// The PLY, OBJ and SVG files of a surface mesh.
#include "output/mesh_files.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <locale>
#include <sstream>
#include <vector>

#include "output/svg_figure.hpp"

namespace frontier::output {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;

namespace {
std::ostringstream classic_stream() {
  std::ostringstream s;
  s.imbue(std::locale::classic());  // a decimal point whatever the global locale
  s.precision(17);
  return s;
}
}  // namespace

std::string to_ply(const SurfaceMesh& mesh, const std::string& comment) {
  std::ostringstream s = classic_stream();
  s << "ply\nformat ascii 1.0\ncomment " << comment << "\nelement vertex " << mesh.vertices.size()
    << "\nproperty double x\nproperty double y\nproperty double z\nelement face " << mesh.triangles.size()
    << "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const Vec3& v : mesh.vertices) s << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
  for (const auto& t : mesh.triangles) s << "3 " << t[0] << ' ' << t[1] << ' ' << t[2] << '\n';
  return s.str();
}

std::string to_obj(const SurfaceMesh& mesh, const std::string& comment) {
  std::ostringstream s = classic_stream();
  s << "# " << comment << "\n# " << mesh.vertices.size() << " vertices, " << mesh.triangles.size()
    << " triangles\n";
  for (const Vec3& v : mesh.vertices) s << "v " << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
  for (const auto& t : mesh.triangles) s << "f " << t[0] + 1 << ' ' << t[1] + 1 << ' ' << t[2] + 1 << '\n';
  return s.str();
}

std::string surface_svg(const SurfaceMesh& outer, const SurfaceMesh& interior, const SvgView& view) {
  const double az = view.azimuth_deg * M_PI / 180, el = view.elevation_deg * M_PI / 180;
  // The viewer's frame: towards the viewer e, screen right r, screen up u (r x u = e).
  const Vec3 e(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
  const Vec3 r(-std::sin(az), std::cos(az), 0);
  const Vec3 u = e.cross(r);
  const Vec3 light = (view.light.x() * r + view.light.y() * u + view.light.z() * e).normalized();

  Eigen::AlignedBox3d box;
  for (const Vec3& v : outer.vertices) box.extend(v);
  for (const Vec3& v : interior.vertices) box.extend(v);
  if (box.isEmpty()) box.extend(Vec3::Zero());
  // Fit the projected bounding box (all eight corners) into the picture, with a margin for the labels.
  Eigen::AlignedBox2d screen;
  for (int k = 0; k < 8; ++k) {
    const Vec3 p = box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(k));
    screen.extend(Vec2(p.dot(r), p.dot(u)));
  }
  const double margin = 60;
  const double w = view.width, h = view.height;
  const double span = std::max(screen.sizes().maxCoeff(), 1e-300);
  const double zoom = std::min((w - 2 * margin) / std::max(screen.sizes().x(), span * 1e-3),
                               (h - 2 * margin) / std::max(screen.sizes().y(), span * 1e-3));
  const Vec2 centre = screen.center();
  auto to_screen = [&](const Vec3& p) {
    return Vec2(w / 2 + zoom * (p.dot(r) - centre.x()), h / 2 - zoom * (p.dot(u) - centre.y()));
  };

  struct Face {
    double depth;
    Vec2 a, b, c;
    int red, green, blue;
    double opacity;
  };
  std::vector<Face> faces;
  auto collect = [&](const SurfaceMesh& m, bool is_outer) {
    for (const auto& t : m.triangles) {
      const Vec3& a = m.vertices[static_cast<size_t>(t[0])];
      const Vec3& b = m.vertices[static_cast<size_t>(t[1])];
      const Vec3& c = m.vertices[static_cast<size_t>(t[2])];
      Vec3 n = (b - a).cross(c - a);
      const double len = n.norm();
      n = len > 0 ? Vec3(n / len) : Vec3(e);
      // Lambert: outward normals of the outer surface; interior sheets are lit from either side. Faces of
      // the outer surface turned away from the viewer are its inside, seen through it: lit as if from behind.
      double lambert = n.dot(light);
      if (!is_outer || n.dot(e) < 0) lambert = std::abs(lambert);
      const double shade = 0.25 + 0.75 * std::max(lambert, 0.0);
      const int base[3] = {is_outer ? 70 : 235, is_outer ? 130 : 135, is_outer ? 210 : 45};
      auto channel = [shade](int b0) {
        return std::clamp(static_cast<int>(std::lround(b0 * shade)), 0, 255);
      };
      faces.push_back(Face{(a + b + c).dot(e) / 3, to_screen(a), to_screen(b), to_screen(c), channel(base[0]),
                           channel(base[1]), channel(base[2]),
                           is_outer ? view.outer_opacity : view.interior_opacity});
    }
  };
  collect(outer, true);
  collect(interior, false);
  std::stable_sort(faces.begin(), faces.end(),
                   [](const Face& x, const Face& y) { return x.depth < y.depth; });

  std::ostringstream s;
  s.imbue(std::locale::classic());
  s.setf(std::ios::fixed);
  s.precision(2);
  s << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << view.width << "\" height=\"" << view.height
    << "\" viewBox=\"0 0 " << view.width << ' ' << view.height << "\">\n"
    << "<rect x=\"0\" y=\"0\" width=\"" << view.width << "\" height=\"" << view.height
    << "\" fill=\"white\"/>\n";
  if (!view.title.empty())
    s << "<text x=\"" << w / 2 << "\" y=\"24\" text-anchor=\"middle\" font-family=\"sans-serif\" "
      << "font-size=\"16\">" << xml_escape(view.title) << "</text>\n";
  // Axes first, so the surface is drawn over them: three edges of the bounding box from its lowest corner.
  const Vec3 o = box.min();
  const Vec3 ends[3] = {Vec3(box.max().x(), o.y(), o.z()), Vec3(o.x(), box.max().y(), o.z()),
                        Vec3(o.x(), o.y(), box.max().z())};
  const char* names[3] = {"x", "y", "z"};
  s << "<g stroke=\"#444\" stroke-width=\"1\" font-family=\"sans-serif\" font-size=\"12\">\n";
  for (int k = 0; k < 3; ++k) {
    const Vec2 a = to_screen(o), b = to_screen(ends[k]);
    s << "<line x1=\"" << a.x() << "\" y1=\"" << a.y() << "\" x2=\"" << b.x() << "\" y2=\"" << b.y()
      << "\"/>\n";
    const Vec2 dir = (b - a).norm() > 0 ? Vec2((b - a).normalized()) : Vec2(1, 0);
    const Vec2 label = b + 14 * dir;
    std::ostringstream range;
    range.imbue(std::locale::classic());
    range.precision(3);
    range << names[k] << " [" << o[k] << ", " << ends[k][k] << "]";
    s << "<text x=\"" << label.x() << "\" y=\"" << label.y() << "\" stroke=\"none\" fill=\"#222\" "
      << "text-anchor=\"middle\">" << xml_escape(range.str()) << "</text>\n";
  }
  s << "</g>\n<g stroke-linejoin=\"round\" stroke-width=\"0.4\">\n";
  for (const Face& f : faces) {
    s << "<polygon points=\"" << f.a.x() << ',' << f.a.y() << ' ' << f.b.x() << ',' << f.b.y() << ' '
      << f.c.x() << ',' << f.c.y() << "\" fill=\"rgb(" << f.red << ',' << f.green << ',' << f.blue
      << ")\" stroke=\"rgb(" << f.red << ',' << f.green << ',' << f.blue << ")\" fill-opacity=\"" << f.opacity
      << "\" stroke-opacity=\"" << f.opacity << "\"/>\n";
  }
  s << "</g>\n</svg>\n";
  return s.str();
}

}  // namespace frontier::output
