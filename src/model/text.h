// Numbers in error messages and reports: shortest readable form of a double.
#ifndef CRUSH_MODEL_TEXT_H
#define CRUSH_MODEL_TEXT_H

#include <sstream>
#include <string>

namespace crush {

// value printed with `precision` significant digits (17 round-trips any double).
inline std::string number_text(double value, int precision = 17) {
  std::ostringstream out;
  out.precision(precision);
  out << value;
  return out.str();
}

}  // namespace crush

#endif
