#include "kecra/core/units.hpp"

#include <iomanip>
#include <sstream>

namespace kecra {

std::string Fixed(double value, int decimals) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(decimals) << value;
  return out.str();
}

std::string Cm(double metres) { return Fixed(metres * 100.0, 1); }

std::string Deg(double radians, int decimals) { return Fixed(Degrees(radians), decimals); }

}  // namespace kecra
