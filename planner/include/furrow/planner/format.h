#pragma once
/// \file format.h
/// Numbers in text for people (messages, details, reports, titles): furrow's one formatter.
/// Files for programs write numbers in their shortest exact form instead (io::format_double).

#include <cstdio>
#include <string>

namespace furrow {

/// `v` with `digits` significant digits, as printf's %.*g: 0.01235, 1.2e-05.
inline std::string format_sig(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.*g", digits, v);
  return buf;
}

/// `v` with `decimals` digits after the point, as printf's %.*f: 0.012.
inline std::string format_fixed(double v, int decimals) {
  char buf[352];  // %f of the largest double needs 309 digits before the point
  std::snprintf(buf, sizeof(buf), "%.*f", decimals, v);
  return buf;
}

}  // namespace furrow
