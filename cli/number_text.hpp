// A finite number from command-line text, or a clear error naming the option it came from.
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>

namespace frontier::cli {

/// The number `text` spells, all of it; throws std::invalid_argument("what: 'text' is not a finite
/// number") otherwise.
inline double parse_finite(const std::string& text, const std::string& what) {
  std::size_t used = 0;
  double x = 0;
  try {
    x = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (text.empty() || used != text.size() || !std::isfinite(x))
    throw std::invalid_argument(what + ": '" + text + "' is not a finite number");
  return x;
}

}  // namespace frontier::cli
