//===- frontier_ad.cpp - The frontier-ad command --------------------------===//
//
//   frontier-ad INPUT.cpp --function NAME[,NAME...] --wrt P1[,P2,...] [--augment] [--namespace NS]
//               [-o OUT] [-- extra clang arguments]
//
// Writes the multi-directional tangent of each NAME (see codegen/lib/tangent_generator.h) to OUT, or to
// standard output. OUT is written completely or not at all: on any error nothing is written and the exit
// status is 1.
//
//===----------------------------------------------------------------------===//
#include <cstdio>
#include <string>
#include <vector>

#include "llvm/ADT/SmallString.h"
#include "llvm/Support/CommandLine.h"
#include "llvm/Support/FileSystem.h"
#include "llvm/Support/Path.h"
#include "llvm/Support/Process.h"
#include "llvm/Support/raw_ostream.h"
#include "transformer.h"

namespace cl = llvm::cl;

namespace {

cl::OptionCategory category("frontier-ad options");
cl::opt<std::string> input(cl::Positional, cl::desc("<input.cpp>"), cl::Required, cl::cat(category));
cl::list<std::string> functions("function", cl::desc("Function(s) to differentiate"), cl::CommaSeparated,
                                cl::OneOrMore, cl::value_desc("NAME[,NAME...]"), cl::cat(category));
cl::list<std::string> wrt("wrt", cl::desc("Independent parameters (with --augment: v by default, or u)"),
                          cl::CommaSeparated, cl::value_desc("P1[,P2,...]"), cl::cat(category));
cl::opt<bool> augment("augment",
                      cl::desc("Build the boundary system of the residual NAME(u, v, RW) (the paper's eq. 6) and "
                               "differentiate it"),
                      cl::cat(category));
cl::opt<std::string> output("o", cl::desc("Output file (default: standard output)"), cl::value_desc("file"),
                            cl::cat(category));
cl::opt<std::string> namespace_name("namespace", cl::desc("Wrap the generated code in this namespace"),
                                    cl::value_desc("NS"), cl::cat(category));

// Writes `text` to `path` through a temporary file in the same folder, so that `path` is never partial.
bool write_atomically(const std::string& path, const std::string& text) {
  llvm::SmallString<256> temp;
  int fd = -1;
  const std::string model = path + ".tmp-%%%%%%";
  if (std::error_code ec = llvm::sys::fs::createUniqueFile(model, fd, temp)) {
    llvm::errs() << "frontier-ad: error: cannot write '" << path << "': " << ec.message() << "\n";
    return false;
  }
  {
    llvm::raw_fd_ostream out(fd, /*shouldClose=*/true);
    out << text;
    out.flush();
    if (out.has_error()) {
      llvm::errs() << "frontier-ad: error: cannot write '" << path << "': " << out.error().message() << "\n";
      out.clear_error();
      llvm::sys::fs::remove(temp);
      return false;
    }
  }
  if (std::error_code ec = llvm::sys::fs::rename(temp, path)) {
    llvm::errs() << "frontier-ad: error: cannot write '" << path << "': " << ec.message() << "\n";
    llvm::sys::fs::remove(temp);
    return false;
  }
  return true;
}

}  // namespace

int main(int argc, const char** argv) {
  // Everything after `--` goes to the parser, as for Clang's own tools.
  std::vector<const char*> own;
  std::vector<std::string> clang_args;
  bool after = false;
  for (int i = 0; i < argc; ++i) {
    if (!after && std::string(argv[i]) == "--") {
      after = true;
    } else if (after) {
      clang_args.emplace_back(argv[i]);
    } else {
      own.push_back(argv[i]);
    }
  }
  cl::HideUnrelatedOptions(category);
  cl::SetVersionPrinter([](llvm::raw_ostream& os) { os << "frontier-ad " << frontier::ad::kVersion << "\n"; });
  if (!cl::ParseCommandLineOptions(static_cast<int>(own.size()), own.data(),
                                   "frontier-ad: multi-directional tangent-mode source transformation for C++\n",
                                   &llvm::errs())) {
    return 2;
  }
  if (augment && functions.size() != 1) {
    llvm::errs() << "frontier-ad: error: --augment takes exactly one --function\n";
    return 2;
  }

  frontier::ad::TransformRequest request;
  request.input_path = input;
  request.functions.assign(functions.begin(), functions.end());
  request.wrt.assign(wrt.begin(), wrt.end());
  request.augment = augment;
  request.namespace_name = namespace_name;
  request.clang_args = clang_args;
  request.resource_dir = FRONTIER_CLANG_RESOURCE_DIR;

  const frontier::ad::TransformResult result = frontier::ad::transform(request);
  if (!result.ok) return 1;
  if (output.empty()) {
    llvm::outs() << result.code;
    return 0;
  }
  return write_atomically(output, result.code) ? 0 : 1;
}
