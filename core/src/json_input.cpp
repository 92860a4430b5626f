#include "json_input.h"

namespace ctab::detail {
namespace {
struct TooDeep {};
}  // namespace

Result<nlohmann::json> parseJsonText(const std::string& text, const std::string& path) {
  const auto limit = [](int depth, nlohmann::json::parse_event_t, nlohmann::json&) {
    if (depth > kMaxJsonDepth) throw TooDeep{};
    return true;
  };
  try {
    return nlohmann::json::parse(text, limit);
  } catch (const TooDeep&) {
    return fileError(path, "is not JSON the tools read: nested deeper than " +
                               std::to_string(kMaxJsonDepth) + " levels");
  } catch (const nlohmann::json::exception& e) {
    std::string what = e.what();
    for (char& c : what)
      if (c == '\n' || c == '\r') c = ' ';
    return fileError(path, "is not valid JSON: " + what);
  }
}

}  // namespace ctab::detail
