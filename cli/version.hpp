// The version every document that frontier writes states, and `frontier --version` prints: the project's
// own, from CMake's project(VERSION), so that it is written once.
#pragma once

namespace frontier::cli {

inline constexpr const char* kVersion = FRONTIER_VERSION;

}  // namespace frontier::cli
