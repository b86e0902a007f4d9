#include "kecra/core/units.hpp"

#include <iomanip>
#include <sstream>

namespace kecra {

std::string Cm(double metres) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(1) << metres * 100.0;
  return out.str();
}

std::string Deg(double radians, int decimals) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(decimals) << Degrees(radians);
  return out.str();
}

}  // namespace kecra
