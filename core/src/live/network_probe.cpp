#include "ctab/live/network_probe.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <netdb.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>

namespace ctab {
namespace {

int defaultPort(const std::string& scheme) {
  if (scheme == "http" || scheme == "mjpeg") return 80;
  if (scheme == "https") return 443;
  if (scheme == "rtsp" || scheme == "rtsps") return 554;
  if (scheme == "rtmp") return 1935;
  return 0;
}

// Closes the socket however the probe ends.
struct Socket {
  int fd = -1;
  ~Socket() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

Result<UrlParts> parseUrl(const std::string& url) {
  const auto schemeEnd = url.find("://");
  if (schemeEnd == std::string::npos || schemeEnd == 0)
    return fileError(url, "not a URL (scheme://host[:port]/...)");
  UrlParts parts;
  parts.scheme = url.substr(0, schemeEnd);
  std::transform(parts.scheme.begin(), parts.scheme.end(), parts.scheme.begin(),
                 [](unsigned char c) { return char(std::tolower(c)); });
  std::string authority = url.substr(schemeEnd + 3);
  authority = authority.substr(0, authority.find_first_of("/?#"));
  if (const auto at = authority.rfind('@'); at != std::string::npos) authority.erase(0, at + 1);
  std::string port;
  if (!authority.empty() && authority.front() == '[') {  // [IPv6]:port
    const auto close = authority.find(']');
    if (close == std::string::npos) return fileError(url, "unclosed '[' in the host");
    parts.host = authority.substr(1, close - 1);
    if (close + 1 < authority.size() && authority[close + 1] == ':') port = authority.substr(close + 2);
  } else if (const auto colon = authority.rfind(':'); colon != std::string::npos) {
    parts.host = authority.substr(0, colon);
    port = authority.substr(colon + 1);
  } else {
    parts.host = authority;
  }
  if (parts.host.empty()) return fileError(url, "no host in the URL");
  if (!port.empty()) {
    if (port.size() > 5 || !std::all_of(port.begin(), port.end(), ::isdigit) ||
        std::stoi(port) < 1 || std::stoi(port) > 65535)
      return fileError(url, "the port '" + port + "' is not a number 1-65535");
    parts.port = std::stoi(port);
  } else {
    parts.port = defaultPort(parts.scheme);
  }
  return parts;
}

Status probeStreamHost(const std::string& url, int timeoutMs) {
  auto parts = parseUrl(url);
  if (!parts) return parts.error();
  if (parts->scheme == "udp" || parts->scheme == "rtp" || parts->port == 0) return {};
  const std::string where = parts->host + ":" + std::to_string(parts->port);
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  if (int e = ::getaddrinfo(parts->host.c_str(), std::to_string(parts->port).c_str(), &hints, &found);
      e != 0 || !found)
    return fileError(url, "cannot find the host '" + parts->host + "' (" + ::gai_strerror(e) + ")");
  char seconds[32];
  std::snprintf(seconds, sizeof seconds, "%g", timeoutMs / 1000.0);
  std::string failure = "no answer from " + where + " within " + seconds + " s";
  for (addrinfo* a = found; a; a = a->ai_next) {
    Socket s;
    s.fd = ::socket(a->ai_family, a->ai_socktype, a->ai_protocol);
    if (s.fd < 0) continue;
    ::fcntl(s.fd, F_SETFL, ::fcntl(s.fd, F_GETFL) | O_NONBLOCK);
    int result = ::connect(s.fd, a->ai_addr, a->ai_addrlen);
    int error = result == 0 ? 0 : errno;
    if (error == EINPROGRESS) {
      pollfd p{s.fd, POLLOUT, 0};
      if (::poll(&p, 1, timeoutMs) <= 0) continue;  // no answer in time
      socklen_t length = sizeof error;
      ::getsockopt(s.fd, SOL_SOCKET, SO_ERROR, &error, &length);
    }
    if (error == 0) {
      ::freeaddrinfo(found);
      return {};
    }
    failure = error == ECONNREFUSED
                  ? "connection refused at " + where + " (is the stream's server running?)"
                  : "cannot connect to " + where + ": " + std::strerror(error);
  }
  ::freeaddrinfo(found);
  return fileError(url, failure);
}

}  // namespace ctab
