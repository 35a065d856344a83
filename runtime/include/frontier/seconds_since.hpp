// Wall-clock seconds since a steady-clock instant: the unit of every timing that the runtime and the command
// line report.
#pragma once

#include <chrono>

namespace frontier {

inline double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace frontier
