// frontier-import: a robot description (a URDF file, or a Denavit-Hartenberg table in JSON) as a mechanism
// file for mechanisms/.
//
//   frontier-import ROBOT.urdf --tip LINK [--base LINK] [--outputs x,y,z] [--name NAME] [-o FILE.cpp]
//   frontier-import ROBOT.dh.json [--outputs ...] [--name NAME] [-o FILE.cpp]
//
// The outputs default to the coordinates of the tip point that move; joints that cannot move them are held
// with a note. Errors are one line 'FILE: error: ...' and nothing is written (exit 1; 2 for a bad command
// line).
#include <console_bridge/console.h>
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <filesystem>
#include <fstream>

#include "lib/dh_chain.hpp"
#include "lib/mechanism_writer.hpp"
#include "lib/urdf_chain.hpp"

namespace {

namespace fi = frontier::import;

struct Args {
  std::string input, base, tip, outputs, name, out;
};

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// "x,z" as coordinate indices, in the order given.
std::vector<int> parse_outputs(const std::string& text) {
  std::vector<int> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    const int k = item == "x" ? 0 : item == "y" ? 1 : item == "z" ? 2 : -1;
    if (k < 0) throw fi::ImportError("--outputs takes x, y and z, comma separated, not '" + item + "'");
    if (std::find(out.begin(), out.end(), k) != out.end())
      throw fi::ImportError("--outputs names '" + item + "' twice");
    out.push_back(k);
  }
  if (out.empty()) throw fi::ImportError("--outputs names no coordinate");
  return out;
}

fi::KinematicChain read_chain(const Args& args) {
  if (ends_with(args.input, ".json")) {
    if (!args.base.empty() || !args.tip.empty())
      throw fi::ImportError("--base and --tip apply to URDF files; a DH table is one chain");
    return fi::chain_from_dh(args.input);
  }
  return fi::chain_from_urdf(args.input, args.base, args.tip);
}

std::string mechanism_name(const Args& args) {
  if (!args.name.empty()) return args.name;
  if (!args.out.empty()) return std::filesystem::path(args.out).stem().string();
  std::string stem = std::filesystem::path(args.input).filename().string();
  return stem.substr(0, stem.find('.'));
}

// The file, written through a temporary beside it: complete or not at all.
void write_atomically(const std::string& path, const std::string& text) {
  const std::string temporary = path + ".tmp-import";
  {
    std::ofstream out(temporary);
    out << text;
    if (!out.flush()) throw fi::ImportError("cannot write " + path);
  }
  std::filesystem::rename(temporary, path);
}

int run(const Args& args) {
  fi::KinematicChain chain = read_chain(args);
  fi::WriterOptions options;
  options.name = mechanism_name(args);
  const std::vector<int> moving = fi::moving_coordinates(chain);
  if (args.outputs.empty()) {
    options.outputs = moving;
    for (int k = 0; k < 3; ++k) {
      if (std::find(moving.begin(), moving.end(), k) == moving.end())
        options.notes.push_back(
            fmt::format("{} of the tip point does not move: it is not an output", "xyz"[k]));
    }
  } else {
    options.outputs = parse_outputs(args.outputs);
    for (int k : options.outputs)
      if (std::find(moving.begin(), moving.end(), k) == moving.end())
        throw fi::ImportError(fmt::format("{} of the tip point never moves: it has no boundary", "xyz"[k]));
  }
  for (const std::string& note : fi::hold_joints_that_cannot_move(chain, options.outputs))
    options.notes.push_back(note);
  const std::string source = fi::mechanism_source(chain, options);
  if (args.out.empty()) {
    fmt::print("{}", source);
  } else {
    write_atomically(args.out, source);
  }
  for (const std::string& note : options.notes) fmt::print(stderr, "{}: note: {}\n", args.input, note);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"frontier-import: a URDF robot or a DH table as a Frontier mechanism file"};
  Args args;
  app.add_option("input", args.input, "ROBOT.urdf, or a DH table ROBOT.json")->required();
  app.add_option("--base", args.base, "URDF: the chain's first link (default: the root)");
  app.add_option("--tip", args.tip, "URDF: the link whose origin is the tip point (default: the only leaf)");
  app.add_option("--outputs", args.outputs,
                 "Coordinates of the tip point: x,y | x,y,z | x,z ... "
                 "(default: those that move)");
  app.add_option("--name", args.name, "The mechanism's name, in its comments (default: the file's stem)");
  app.add_option("-o", args.out, "The mechanism file to write (default: standard output)");
  CLI11_PARSE(app, argc, argv);
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_NONE);  // urdfdom's own messages
  try {
    return run(args);
  } catch (const fi::ImportError& e) {
    fmt::print(stderr, "{}: error: {}\n", args.input, e.what());
  } catch (const std::exception& e) {
    fmt::print(stderr, "{}: error: {}\n", args.input, e.what());
  }
  return 1;
}
