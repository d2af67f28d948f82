#pragma once
// Small formatting helpers shared by the URDF loader's error messages.

#include <sstream>
#include <string>

namespace pemo::multibody::detail {

inline std::string inQuotes(const std::string& s) {
  return "'" + s + "'";
}

/// Shortest round-trip-ish text of a number (std::to_string would print 1e-5 as 0.000010).
inline std::string number(double value) {
  std::ostringstream out;
  out.precision(10);
  out << value;
  return out.str();
}

}  // namespace pemo::multibody::detail
