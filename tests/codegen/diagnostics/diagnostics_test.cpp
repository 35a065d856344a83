// frontier-ad reports what it cannot differentiate as `file:line:col: error: ...`, exits non-zero and
// writes no output file: a derivative is never silently wrong. Each test runs the real command.
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace {

namespace fs = std::filesystem;

struct ToolRun {
  int status = -1;
  std::string output;  // stdout and stderr together
};

ToolRun run(const std::string& args) {
  ToolRun r;
  const std::string command = std::string(FRONTIER_AD_EXE) + " " + args + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe)) r.output += buffer.data();
  const int status = pclose(pipe);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

class Diagnostics : public ::testing::Test {
 protected:
  void SetUp() override {
    out_dir_ = fs::temp_directory_path() / ("frontier-ad-diag-" + std::to_string(::getpid()));
    fs::create_directories(out_dir_);
  }
  void TearDown() override { fs::remove_all(out_dir_); }

  // Runs frontier-ad on inputs/FILE and expects the error `FILE:LOCATION: error: MESSAGE...`.
  void expect_error(const std::string& file, const std::string& args, const std::string& location,
                    const std::string& message) {
    const std::string input = std::string(DIAGNOSTICS_INPUTS) + "/" + file;
    const fs::path out = out_dir_ / (file + ".hpp");
    const ToolRun r = run(input + " " + args + " -o " + out.string());
    EXPECT_NE(r.status, 0) << r.output;
    const std::string expected = input + (location.empty() ? "" : ":" + location) + ": error: " + message;
    EXPECT_NE(r.output.find(expected), std::string::npos) << "expected: " << expected << "\ngot:\n" << r.output;
    EXPECT_FALSE(fs::exists(out)) << "an output file was written despite the error";
  }

  fs::path out_dir_;
};

TEST_F(Diagnostics, GotoIsRejectedAtTheStatement) {
  expect_error("goto.cpp", "--function f --wrt x", "3:3", "goto is not supported by frontier-ad");
}

TEST_F(Diagnostics, RecursionIsRejectedAtTheRecursiveCall) {
  expect_error("recursion.cpp", "--function power --wrt x", "3:14",
               "recursive call of 'power' is not supported by frontier-ad");
}

TEST_F(Diagnostics, VirtualMemberCallIsRejected) {
  expect_error("member_call.cpp", "--function f --wrt q", "4:53",
               "member function calls are not supported by frontier-ad");
}

TEST_F(Diagnostics, CallThroughFunctionPointerIsRejected) {
  expect_error("indirect_call.cpp", "--function f --wrt x", "4:7", "indirect calls");
}

TEST_F(Diagnostics, CallOfFunctionWithoutBodyIsRejected) {
  expect_error("no_body.cpp", "--function f --wrt x", "2:39",
               "call to 'external_model', which has no body in this translation unit and no derivative rule");
}

TEST_F(Diagnostics, MathFunctionWithoutRuleIsRejected) {
  expect_error("no_rule.cpp", "--function f --wrt x", "2:35",
               "call to 'erf', which has no body in this translation unit and no derivative rule");
}

TEST_F(Diagnostics, WrtNameThatIsNotAParameter) {
  expect_error("wrt_params.cpp", "--function f --wrt q", "1:6", "'q' is not a parameter of 'f'");
}

TEST_F(Diagnostics, WrtNameThatIsNotFloatingPoint) {
  expect_error("wrt_params.cpp", "--function f --wrt n", "1:22",
               "'n' is not a floating-point parameter of 'f' and cannot be an independent");
}

TEST_F(Diagnostics, MissingFunction) {
  expect_error("wrt_params.cpp", "--function nope --wrt x", "1:1",
               "no definition of a function named 'nope' in this file");
}

TEST_F(Diagnostics, FileThatDoesNotCompileGivesClangsError) {
  expect_error("does_not_compile.cpp", "--function f --wrt x", "1:39", "use of undeclared identifier");
}

TEST_F(Diagnostics, CaseLabelInsideANestedStatementIsRejected) {
  // A switch is supported with its labels directly in its body; a label inside a nested block is not.
  expect_error("switch.cpp", "--function f --wrt x", "5:9",
               "a case label inside a nested statement of its switch is not supported by frontier-ad");
}

TEST_F(Diagnostics, MultiDimensionalArrayIsRejected) {
  expect_error("multi_dim.cpp", "--function f --wrt x", "2:10", "multi-dimensional arrays are not supported");
}

TEST_F(Diagnostics, AugmentNeedsDeclaredSizes) {
  expect_error("augment_sizes.cpp", "--function ResidualW --augment", "1:30",
               "--augment needs the size of 'u' in the declaration");
}

TEST_F(Diagnostics, MutableGlobalIsRejected) {
  expect_error("mutable_global.cpp", "--function f --wrt x", "2:35", "global variable 'gain' is not a constant");
}

TEST_F(Diagnostics, RangeBasedForIsRejected) {
  expect_error("range_for.cpp", "--function f --wrt x", "4:3", "range-based for loops are not supported");
}

TEST_F(Diagnostics, UnreadableInputFile) {
  expect_error("no_such_file.cpp", "--function f --wrt x", "", "cannot read the file");
}

TEST_F(Diagnostics, UnwritableOutputLeavesNothingBehind) {
  const std::string input = std::string(DIAGNOSTICS_INPUTS) + "/wrt_params.cpp";
  const ToolRun r = run(input + " --function f --wrt x -o /nonexistent-folder/out.hpp");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.output.find("error: cannot write '/nonexistent-folder/out.hpp'"), std::string::npos) << r.output;
}

TEST_F(Diagnostics, ValidInputSucceedsAndWritesTheFile) {
  // The counterpart of every test above: the same kind of call on supported code works.
  const std::string input = std::string(DIAGNOSTICS_INPUTS) + "/wrt_params.cpp";
  const fs::path out = out_dir_ / "ok.hpp";
  const ToolRun r = run(input + " --function f --wrt x -o " + out.string());
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(fs::exists(out));
}

}  // namespace
