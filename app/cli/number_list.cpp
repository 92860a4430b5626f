#include "number_list.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace ctab::cli {

bool parseFiniteNumber(const std::string& text, double& out) {
  const char* begin = text.c_str();
  while (*begin == ' ' || *begin == '\t')
    ++begin;
  if (*begin == '\0') return false;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(begin, &end);
  if (end == begin || errno == ERANGE || !std::isfinite(v)) return false;
  while (*end == ' ' || *end == '\t' || *end == '\r')
    ++end;
  if (*end != '\0') return false;
  out = v;
  return true;
}

Result<std::vector<double>> parseNumberList(const std::string& text, std::size_t count,
                                            const std::string& what) {
  std::vector<double> values;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text.find(',', start);
    const std::string field =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    double v;
    if (!parseFiniteNumber(field, v))
      return Error{what + ": '" + field + "' is not a finite number (expected " +
                   std::to_string(count) + " numbers separated by commas)"};
    values.push_back(v);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (values.size() != count)
    return Error{what + ": expected " + std::to_string(count) +
                 " numbers separated by commas, got " + std::to_string(values.size())};
  return values;
}

}  // namespace ctab::cli
