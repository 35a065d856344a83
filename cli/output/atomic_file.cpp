// Atomic file writing: temporary file, flush, rename.
#include "output/atomic_file.hpp"

#include <unistd.h>

#include <fstream>
#include <system_error>

namespace frontier::output {

namespace fs = std::filesystem;

void prepare_output_directory(const fs::path& dir) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec)) {
    throw OutputError("the output path " + dir.string() + " exists and is not a folder");
  }
  fs::create_directories(dir, ec);
  if (ec) throw OutputError("cannot create the output folder " + dir.string() + ": " + ec.message());
  const fs::path probe = dir / (".frontier-write-test-" + std::to_string(::getpid()));
  {
    std::ofstream f(probe);
    if (!f) throw OutputError("cannot write in the output folder " + dir.string() + " (permissions?)");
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
