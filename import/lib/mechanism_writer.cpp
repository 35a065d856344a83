// Writes a chain as C++: one block of straight-line code per step (the origin's translation and rotation,
// then the joint's turn or shift), on the pose (R, t) of the current link. Zero terms are left out, so an
// arm whose axes and offsets lie along the frame's axes reads almost as one would write it by hand.
#include "lib/mechanism_writer.hpp"

#include <fmt/format.h>

#include <cmath>
#include <sstream>

namespace frontier::import {

namespace {

constexpr const char* kCoordinates[3] = {"x", "y", "z"};

// A number as C++ source: exact to the bit, and short for the integers and the values of unit axes.
std::string literal(double x) {
  if (x == std::round(x) && std::fabs(x) < 1e6) return fmt::format("{}", static_cast<long long>(x));
  return fmt::format("{:.17g}", x);
}

// Rounding leftovers of rotations (cos(pi/2) = 6e-17) read as the 0 and 1 they stand for.
double snap(double x) {
  if (std::fabs(x) < 1e-15) return 0;
  if (std::fabs(std::fabs(x) - 1) < 1e-15) return x > 0 ? 1 : -1;
  return x;
}

// A sum of coefficient * factor terms, the zero ones left out ("0" when all are); factor "" is 1.
std::string linear(const std::vector<std::pair<double, std::string>>& terms) {
  std::string out;
  for (const auto& [k, factor] : terms) {
    if (k == 0) continue;
    std::string term = factor.empty()      ? literal(std::fabs(k))
                       : std::fabs(k) == 1 ? factor
                                           : literal(std::fabs(k)) + " * " + factor;
    if (out.empty()) {
      out = (k < 0 ? "-" : "") + term;
    } else {
      out += (k < 0 ? " - " : " + ") + term;
    }
  }
  return out.empty() ? "0" : out;
}

// Entry (i, j) of R * M where M's entries are sums of coefficient * factor.
using Entry = std::vector<std::pair<double, std::string>>;
std::string product_entry(int i, int j, const Entry (&m)[3][3]) {
  std::vector<std::pair<double, std::string>> terms;
  std::string out;
  for (int k = 0; k < 3; ++k) {
    const std::string r = fmt::format("R[{}]", 3 * i + k);
    for (const auto& [coefficient, factor] : m[k][j]) {
      if (coefficient == 0) continue;
      terms.emplace_back(coefficient, factor.empty() ? r : r + " * " + factor);
    }
  }
  return linear(terms);
}

bool is_identity(const Entry (&m)[3][3]) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      double constant = 0, other = 0;
      for (const auto& [k, factor] : m[i][j]) (factor.empty() ? constant : other) += std::fabs(k);
      if (other != 0 || constant != (i == j ? 1.0 : 0.0)) return false;
    }
  }
  return true;
}

// R <- R * M, through temporaries so that every entry reads the old R.
void write_rotation(std::ostringstream& out, const Entry (&m)[3][3], const std::string& tag) {
  if (is_identity(m)) return;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      out << fmt::format("  const double {}{}{} = {};\n", tag, i, j, product_entry(i, j, m));
  for (int i = 0; i < 9; ++i)  // one row of R a line
    out << fmt::format("{}R[{}] = {}{}{};{}", i % 3 == 0 ? "  " : "", i, tag, i / 3, i % 3,
                       i % 3 == 2 ? "\n" : " ");
}

void constant_matrix(const Eigen::Matrix3d& rotation, Entry (&m)[3][3]) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m[i][j] = {{snap(rotation(i, j)), ""}};
}

// The turn by q about the unit axis a: c I + s [a]x + (1 - c) a a^T, with c = cos q, s = sin q.
void turn_matrix(const Eigen::Vector3d& axis, const std::string& c, const std::string& s, Entry (&m)[3][3]) {
  const Eigen::Vector3d a = axis.unaryExpr(&snap);
  const double cross[3][3] = {{0, -a[2], a[1]}, {a[2], 0, -a[0]}, {-a[1], a[0], 0}};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const double outer = snap(a[i] * a[j]);
      m[i][j] = {{outer, ""}, {snap((i == j ? 1.0 : 0.0) - outer), c}, {cross[i][j], s}};
    }
  }
}

std::string offset_expression(const Offset& o) {
  std::vector<std::pair<double, std::string>> terms = {{o.constant, ""}};
  if (o.parameter >= 0) terms.emplace_back(snap(o.factor), fmt::format("p[{}]", o.parameter));
  return linear(terms);
}

// t <- t + R d, d the origin's translation of step `j`.
void write_translation(std::ostringstream& out, const ChainJoint& step, std::size_t j) {
  std::string d[3];
  bool any = false;
  for (int k = 0; k < 3; ++k) {
    d[k] = offset_expression(step.origin[k]);
    any = any || d[k] != "0";
  }
  if (!any) return;
  for (int k = 0; k < 3; ++k)
    if (d[k] != "0") out << fmt::format("  const double d{}{} = {};\n", j, kCoordinates[k], d[k]);
  for (int i = 0; i < 3; ++i) {
    std::vector<std::pair<double, std::string>> terms;
    for (int k = 0; k < 3; ++k)
      if (d[k] != "0") terms.emplace_back(1.0, fmt::format("R[{}] * d{}{}", 3 * i + k, j, kCoordinates[k]));
    out << fmt::format("  t[{}] += {};\n", i, linear(terms));
  }
}

std::string describe_step(const ChainJoint& j) {
  const char* kinds[] = {"revolute", "continuous", "prismatic", "fixed"};
  std::string what = kinds[static_cast<int>(j.type)];
  if (j.moves())
    what += fmt::format(", axis ({}, {}, {})", literal(snap(j.axis[0])), literal(snap(j.axis[1])),
                        literal(snap(j.axis[2])));
  if (j.type == ChainJoint::Type::kRevolute || j.type == ChainJoint::Type::kPrismatic)
    what += fmt::format(", q in [{:.6g}, {:.6g}]", j.lower, j.upper);
  return fmt::format("joint '{}' ({}): link '{}' to link '{}'", j.name, what, j.parent_link, j.child_link);
}

// The joint value q_j: from its input, its mimic source, or held at the middle of its range.
std::string joint_value(const KinematicChain& chain, std::size_t j, int input) {
  const ChainJoint& joint = chain.joints[j];
  if (joint.mimic_of)
    return linear({{joint.multiplier, fmt::format("q{}", *joint.mimic_of)}, {joint.offset, ""}}) +
           fmt::format(";  // mimics '{}'", chain.joints[*joint.mimic_of].name);
  if (joint.held) return literal(joint.middle()) + ";  // held: " + joint.held_because;
  if (joint.type == ChainJoint::Type::kContinuous) return fmt::format("v[{}];", input);
  const double middle = 0.5 * (joint.lower + joint.upper), half = 0.5 * (joint.upper - joint.lower);
  return linear({{middle, ""}, {half, fmt::format("sin(v[{}])", input)}}) + ";";
}

void write_step(std::ostringstream& out, const KinematicChain& chain, std::size_t j, int& input) {
  const ChainJoint& step = chain.joints[j];
  out << "\n  // " << describe_step(step) << "\n";
  write_translation(out, step, j);
  Entry m[3][3];
  constant_matrix(step.rotation, m);
  write_rotation(out, m, fmt::format("o{}_", j));
  if (!step.moves()) return;
  out << fmt::format("  const double q{} = {}\n", j, joint_value(chain, j, input));
  if (step.is_input()) ++input;
  if (step.type == ChainJoint::Type::kPrismatic) {
    for (int i = 0; i < 3; ++i) {
      std::vector<std::pair<double, std::string>> terms;
      for (int k = 0; k < 3; ++k) terms.emplace_back(snap(step.axis[k]), fmt::format("R[{}]", 3 * i + k));
      const std::string along = linear(terms);
      if (along != "0") out << fmt::format("  t[{}] += ({}) * q{};\n", i, along, j);
    }
    return;
  }
  out << fmt::format("  const double c{0} = cos(q{0}), s{0} = sin(q{0});\n", j);
  turn_matrix(step.axis, fmt::format("c{}", j), fmt::format("s{}", j), m);
  write_rotation(out, m, fmt::format("r{}_", j));
}

std::string joint_declaration(const ChainJoint& j) {
  if (j.type == ChainJoint::Type::kContinuous) return fmt::format("frontier::free_joint(\"{}\")", j.name);
  return fmt::format("frontier::limited_joint(\"{}\", {}, {}{})", j.name, literal(j.lower), literal(j.upper),
                     j.type == ChainJoint::Type::kPrismatic ? ", \"m\"" : "");
}

// `text` as // comment lines of at most 110 characters, broken between words; `lead` starts the first.
std::string comment(const std::string& lead, const std::string& text) {
  constexpr std::size_t kWidth = 110;
  std::string out, line = "// " + lead;
  std::istringstream words(text);
  for (std::string word; words >> word;) {
    if (line.size() + 1 + word.size() > kWidth) {
      out += line + "\n";
      line = "//";
    }
    line += " " + word;
  }
  return out + line + "\n";
}

std::string escaped(const std::string& text) {
  std::string out;
  for (char c : text) out += c == '"' || c == '\\' ? std::string("\\") + c : std::string(1, c);
  return out;
}

void write_describe(std::ostringstream& out, const KinematicChain& chain, const WriterOptions& options) {
  out << "\nfrontier::MechanismSpec describe() {\n  frontier::MechanismSpec m;\n";
  out << fmt::format("  m.description = \"{}\";\n",
                     escaped(fmt::format("imported from {}: robot '{}', link '{}' to link '{}'", chain.source,
                                         chain.robot, chain.base, chain.tip)));
  std::string outputs;
  for (int k : options.outputs)
    outputs += fmt::format("{}\"{}\"", outputs.empty() ? "" : ", ", kCoordinates[k]);
  out << "  m.outputs = {" << outputs << "};\n";
  for (const ChainJoint& j : chain.joints)
    if (j.is_input()) out << "  m.joints.push_back(" << joint_declaration(j) << ");\n";
  if (!chain.parameters.empty()) {
    out << "  m.parameters = {\n";
    for (const LengthParameter& p : chain.parameters)
      out << fmt::format("      {{\"{}\", {}, \"{}\"}},\n", p.name, literal(p.value), escaped(p.description));
    out << "  };\n";
  }
  out << "  return m;\n}\n";
}

}  // namespace

std::string mechanism_source(const KinematicChain& chain, const WriterOptions& options) {
  int inputs = 0;
  for (const ChainJoint& j : chain.joints) inputs += j.is_input() ? 1 : 0;
  if (inputs == 0)
    throw ImportError("the chain from '" + chain.base + "' to '" + chain.tip +
                      "' has no joint "
                      "that moves the tip");
  if (options.outputs.empty()) throw ImportError("no output coordinate of the tip point moves");
  const int n_out = static_cast<int>(options.outputs.size());
  std::ostringstream out;
  out << comment(
      options.name + ":",
      fmt::format("written by frontier-import from {} (robot '{}'), the chain from link '{}' to link "
                  "'{}'. u: the tip point's coordinates; v: the joint inputs (q = c + r sin v for a "
                  "limited joint, q = v for a free one); p: the lengths of the joints' origins. Import "
                  "it again rather than edit it.",
                  chain.source, chain.robot, chain.base, chain.tip));
  for (const std::string& note : options.notes) out << comment("Note:", note);
  out << "#include <cmath>\n\n#include \"frontier/mechanism.hpp\"\n\n";
  out << fmt::format(
      "void ResidualW(const double u[{}], const double v[{}], double RW[{}]{}) {{\n", n_out, inputs, n_out,
      chain.parameters.empty() ? "" : fmt::format(", const double p[{}]", chain.parameters.size()));
  out << "  // The pose of the current link in the base frame: its orientation R (row-major) and origin t.\n";
  out << "  double R[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};\n  double t[3] = {0, 0, 0};\n";
  int input = 0;
  for (std::size_t j = 0; j < chain.joints.size(); ++j) write_step(out, chain, j, input);
  out << "\n  // The tip point against the outputs.\n";
  for (int i = 0; i < n_out; ++i) out << fmt::format("  RW[{0}] = u[{0}] - t[{1}];\n", i, options.outputs[i]);
  out << "}\n";
  write_describe(out, chain, options);
  return out.str();
}

}  // namespace frontier::import
