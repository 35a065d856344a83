//===- transformer.h - frontier-ad from a source file to generated code ---===//
//
// Parses the user's file with Clang, finds the requested functions, optionally augments a mechanism residual
// into the boundary system of the paper's eq. (6), and writes the tangent routines as one formatted,
// deterministic header.
//
// Input written as a template on one scalar type is analysed through an instantiation on `long double`,
// which the transformer adds to its copy of the file: in that instantiation every type is known, and
// `long double` marks exactly what the template parameter was, so it becomes `T` again in the output.
//
//===----------------------------------------------------------------------===//
#pragma once

#include <string>
#include <vector>

namespace frontier::ad {

inline constexpr const char* kVersion = FRONTIER_VERSION;  // the project's, from CMake

struct TransformRequest {
  std::string input_path;              // the file to read, also the name shown in the banner
  std::vector<std::string> functions;  // with augment: exactly one, the residual NAME(u, v, RW)
  std::vector<std::string> wrt;        // independent parameter names; with augment, defaults to v
  bool augment = false;
  std::string namespace_name;           // wraps the output when not empty
  std::vector<std::string> clang_args;  // extra arguments for the parser
  std::string resource_dir;             // Clang's resource directory, so that <cmath> parses anywhere
};

struct TransformResult {
  bool ok = false;
  std::string code;
};

/// Runs the transformation; diagnostics go to stderr in Clang's `file:line:col: error: ...` format.
TransformResult transform(const TransformRequest& request);

}  // namespace frontier::ad
