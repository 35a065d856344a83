// Denavit-Hartenberg tables as chains: each row's fixed part becomes the origin of a step, its joint the
// step's motion about (or along) z.
#include "lib/dh_chain.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

namespace frontier::import {

namespace {

using nlohmann::json;

double number(const json& row, const char* key, const std::string& where, double fallback = NAN) {
  if (!row.contains(key)) {
    if (!std::isnan(fallback)) return fallback;
    throw ImportError(where + " has no \"" + std::string(key) + "\"");
  }
  if (!row[key].is_number() || !std::isfinite(row[key].get<double>()))
    throw ImportError(where + ": \"" + std::string(key) + "\" must be a finite number");
  return row[key].get<double>();
}

Eigen::Matrix3d rotation_about(const Eigen::Vector3d& axis, double angle) {
  return Eigen::AngleAxisd(angle, axis).toRotationMatrix();
}

// Adds `value` along unit axis `k` of a step's origin: a parameter `name` when it is not zero.
void add_length(ChainJoint& step, int k, double value, const std::string& name, const std::string& what,
                KinematicChain& chain, double factor = 1) {
  if (value == 0) return;
  step.origin[k].parameter = static_cast<int>(chain.parameters.size());
  step.origin[k].factor = factor;
  chain.parameters.push_back({name, value, what});
}

ChainJoint::Type row_type(const json& row, const std::string& where) {
  const std::string type = row.value("type", "revolute");
  if (type == "revolute") return ChainJoint::Type::kRevolute;
  if (type == "continuous") return ChainJoint::Type::kContinuous;
  if (type == "prismatic") return ChainJoint::Type::kPrismatic;
  throw ImportError(where + ": type '" + type + "' is not revolute, continuous or prismatic");
}

}  // namespace

KinematicChain chain_from_dh(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ImportError("cannot be read");
  json doc;
  try {
    doc = json::parse(in);
  } catch (const json::parse_error& e) {
    throw ImportError(std::string("is not valid JSON: ") + e.what());
  }
  if (!doc.is_object() || !doc.contains("joints") || !doc["joints"].is_array() || doc["joints"].empty())
    throw ImportError("has no \"joints\" array of DH rows");
  const std::string convention = doc.value("convention", "standard");
  if (convention != "standard" && convention != "modified")
    throw ImportError("convention '" + convention + "' is not standard or modified");
  const bool modified = convention == "modified";
  KinematicChain chain;
  chain.robot = doc.value("robot", "robot");
  chain.source = path;
  chain.base = "base";
  // In the standard convention a row's fixed part (d, a, alpha) comes after its joint: it is the origin of
  // the next step. `pending` is that fixed part, carried to the next row (or the tool).
  ChainJoint pending;
  pending.name = "base";
  for (std::size_t i = 0; i < doc["joints"].size(); ++i) {
    const json& row = doc["joints"][i];
    const std::string name = row.value("name", "joint" + std::to_string(i + 1));
    const std::string where = "row " + std::to_string(i + 1) + " ('" + name + "')";
    const double theta = number(row, "theta", where, 0.0), d = number(row, "d", where, 0.0),
                 a = number(row, "a", where, 0.0), alpha = number(row, "alpha", where, 0.0);
    ChainJoint step = modified ? ChainJoint{} : pending;
    step.name = name;
    step.type = row_type(row, where);
    step.axis = Eigen::Vector3d::UnitZ();
    if (modified) {
      // Rx(alpha) Tx(a) Rz(theta) Tz(d) = Trans(a, -d sin alpha, d cos alpha) Rx(alpha) Rz(theta) Tz(d).
      add_length(step, 0, a, name + "_a", "the DH a of row '" + name + "'", chain);
      step.rotation = rotation_about(Eigen::Vector3d::UnitX(), alpha);
      if (d != 0) {
        const int k = static_cast<int>(chain.parameters.size());
        chain.parameters.push_back({name + "_d", d, "the DH d of row '" + name + "'"});
        step.origin[1] = {0, std::sin(alpha) == 0 ? -1 : k, -std::sin(alpha)};
        step.origin[2] = {0, std::cos(alpha) == 0 ? -1 : k, std::cos(alpha)};
      }
      step.rotation = step.rotation * rotation_about(Eigen::Vector3d::UnitZ(), theta);
    } else {
      // Rz(theta) Tz(d): theta turns about the joint's own axis, d shifts along it, before the motion.
      step.rotation = step.rotation * rotation_about(Eigen::Vector3d::UnitZ(), theta);
    }
    if (step.type != ChainJoint::Type::kContinuous) {
      step.lower = number(row, "lower", where);
      step.upper = number(row, "upper", where);
      if (!(step.lower < step.upper)) throw ImportError(where + ": \"lower\" must be below \"upper\"");
    }
    chain.joints.push_back(step);
    ChainJoint fixed;
    fixed.name = name + "_fixed";
    fixed.type = ChainJoint::Type::kFixed;
    if (!modified) {
      // Tz(d) Tx(a) Rx(alpha) = Trans(a, 0, d) Rx(alpha), in the frame the joint has turned.
      add_length(fixed, 0, a, name + "_a", "the DH a of row '" + name + "'", chain);
      add_length(fixed, 2, d, name + "_d", "the DH d of row '" + name + "'", chain);
      fixed.rotation = rotation_about(Eigen::Vector3d::UnitX(), alpha);
    }
    pending = fixed;
  }
  ChainJoint tool = pending;
  tool.name = "tool";
  if (doc.contains("tool")) {
    const json& t = doc["tool"];
    if (!t.is_array() || t.size() != 3) throw ImportError("\"tool\" must be [x, y, z]");
    // The tool point is in the last frame, after the last row's fixed part.
    if (!modified) chain.joints.push_back(tool);
    tool = ChainJoint{};
    tool.name = "tool";
    static const char* kAxes[3] = {"x", "y", "z"};
    for (int k = 0; k < 3; ++k) {
      if (!t[k].is_number() || !std::isfinite(t[k].get<double>()))
        throw ImportError("\"tool\" must be [x, y, z], three finite numbers");
      add_length(tool, k, t[k].get<double>(), std::string("tool_") + kAxes[k],
                 std::string(kAxes[k]) + " of the tool point", chain);
    }
  }
  tool.type = ChainJoint::Type::kFixed;
  chain.joints.push_back(tool);
  chain.tip = "tool";
  for (std::size_t i = 0; i < chain.joints.size(); ++i) {
    chain.joints[i].parent_link = i == 0 ? "base" : "frame" + std::to_string(i);
    chain.joints[i].child_link = i + 1 == chain.joints.size() ? "tool" : "frame" + std::to_string(i + 1);
  }
  return chain;
}

}  // namespace frontier::import
