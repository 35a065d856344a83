// Atomic file writing: temporary file, flush, rename.
#include "output/atomic_file.hpp"

#include <unistd.h>

#include <fstream>
#include <system_error>

namespace frontier::output {

namespace fs = std::filesystem;

void check_output_directory(const fs::path& dir) {
  std::error_code ec;
  // The folder itself if it exists, else the nearest one on its path that does: where the first is made.
  fs::path existing = dir;
  while (!existing.empty() && !fs::exists(existing, ec) && existing.parent_path() != existing) {
    existing = existing.parent_path();
  }
  if (existing.empty()) existing = ".";
  if (!fs::is_directory(existing, ec)) {
    throw OutputError(existing == dir ? "the output path " + dir.string() +
                                            " exists and is not a folder; give another --out"
                                      : "cannot create the output folder " + dir.string() + ": " +
                                            existing.string() + " is not a folder; give another --out");
  }
  if (::access(existing.c_str(), W_OK | X_OK) != 0) {
    throw OutputError((existing == dir ? "cannot write in the output folder "
                                       : "cannot create the output folder " + dir.string() + " in ") +
                      existing.string() + " (permissions?); give another --out");
  }
}

void prepare_output_directory(const fs::path& dir) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
    throw OutputError("the output path " + dir.string() + " exists and is not a folder; give another --out");
  }
  fs::create_directories(dir, ec);
  if (ec) {
    throw OutputError("cannot create the output folder " + dir.string() + ": " + ec.message() +
                      "; give another --out");
  }
  const fs::path probe = dir / (".frontier-write-test-" + std::to_string(::getpid()));
  {
    std::ofstream f(probe);
    if (!f) {
      throw OutputError("cannot write in the output folder " + dir.string() +
                        " (permissions?); give another --out");
    }
  }
  fs::remove(probe, ec);
}

void write_file_atomically(const fs::path& path, const std::string& content) {
  const fs::path temporary = path.string() + ".tmp-" + std::to_string(::getpid());
  {
    std::ofstream f(temporary, std::ios::binary | std::ios::trunc);
    if (!f) throw OutputError("cannot write " + temporary.string());
    f.write(content.data(), static_cast<std::streamsize>(content.size()));
    f.flush();
    if (!f) {
      std::error_code ec;
      fs::remove(temporary, ec);
      throw OutputError("writing " + path.string() + " failed (disk full?)");
    }
  }
  std::error_code ec;
  fs::rename(temporary, path, ec);
  if (ec) {
    fs::remove(temporary, ec);
    throw OutputError("cannot move " + temporary.string() + " to " + path.string() + ": " + ec.message());
  }
}

}  // namespace frontier::output
