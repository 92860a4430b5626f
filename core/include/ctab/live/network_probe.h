// Why a stream cannot be opened, in words: FFmpeg only says that it could not. Before
// a URL is handed to it, its host is resolved and its port connected to, so that the
// user reads "connection refused" or "no answer within 3 s" rather than "failed".
#pragma once

#include <string>

#include "ctab/result.h"

namespace ctab {

struct UrlParts {
  std::string scheme, host;
  int port = 0;  ///< the scheme's default when the URL gives none
};

/// @brief The scheme, host and port of "scheme://[user@]host[:port][/...]".
Result<UrlParts> parseUrl(const std::string& url);

/// @brief Connects to the URL's host and port and closes again; the error says what
/// failed (the host unknown, the connection refused, no answer in time). Schemes
/// without a connection (udp) pass unprobed.
Status probeStreamHost(const std::string& url, int timeoutMs);

}  // namespace ctab
