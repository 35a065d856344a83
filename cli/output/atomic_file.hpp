// Output files are written completely or not at all: the content goes to a temporary file beside the
// target, which is renamed over it only once it is written and flushed.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

namespace frontier::output {

class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Checks, creating nothing, that `dir` is a folder that can be written in, or can be created in the nearest
/// folder on its path that exists; throws OutputError saying why not. For a check before a long computation.
void check_output_directory(const std::filesystem::path& dir);

/// Creates `dir` if needed and checks that a file can be written in it; throws OutputError saying why not.
void prepare_output_directory(const std::filesystem::path& dir);

/// Writes `content` to `path` atomically; throws OutputError, leaving any previous file untouched.
void write_file_atomically(const std::filesystem::path& path, const std::string& content);

}  // namespace frontier::output
