// rampart view DIR [--port P] [--log FILE] [--no-serve]
//
// Serves a viewer directory (written by `rampart run … --out DIR`, or here from --log) on 127.0.0.1
// with a small static-file HTTP server: GET and HEAD only, files under DIR only, one process, no
// threads. Ctrl-C (SIGINT) or SIGTERM stops it.
#include <arpa/inet.h>
#include <fmt/format.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "commands.hpp"
#include "rampart/common/error.hpp"
#include "rampart/common/file.hpp"
#include "rampart/common/log.hpp"
#include "rampart/viz/mission_log.hpp"

namespace rampart::cli {

namespace {

namespace fs = std::filesystem;

volatile std::sig_atomic_t g_stop = 0;
void OnSignal(int) { g_stop = 1; }

struct ViewArgs {
  std::string dir;
  int port = 8765;
  std::string log;
  bool no_serve = false;
};

const char* ContentType(const fs::path& p) {
  static const std::map<std::string, const char*> kTypes = {
      {"html", "text/html; charset=utf-8"},
      {"js", "text/javascript; charset=utf-8"},
      {"mjs", "text/javascript; charset=utf-8"},
      {"css", "text/css; charset=utf-8"},
      {"json", "application/json"},
      {"png", "image/png"},
      {"svg", "image/svg+xml"},
      {"ico", "image/x-icon"},
      {"txt", "text/plain; charset=utf-8"},
      {"wasm", "application/wasm"}};
  const auto it = kTypes.find(LowerExtension(p));
  return it == kTypes.end() ? "application/octet-stream" : it->second;
}

int HexValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

/** The request target as a relative path inside the served directory, or empty if it is not one. */
fs::path TargetToRelative(std::string target) {
  target = target.substr(0, target.find_first_of("?#"));
  std::string decoded;
  for (std::size_t i = 0; i < target.size(); ++i) {
    if (target[i] == '%' && i + 2 < target.size() && HexValue(target[i + 1]) >= 0 &&
        HexValue(target[i + 2]) >= 0) {
      decoded += static_cast<char>(HexValue(target[i + 1]) * 16 + HexValue(target[i + 2]));
      i += 2;
    } else {
      decoded += target[i];
    }
  }
  if (decoded.empty() || decoded[0] != '/' || decoded.find('\0') != std::string::npos) return {};
  if (decoded.back() == '/') decoded += "index.html";
  fs::path rel;
  for (const fs::path& part : fs::path(decoded.substr(1))) {
    if (part == ".." || part == "." || part.empty()) return {};  // never leave the directory
    rel /= part;
  }
  return rel;
}

void SendAll(int fd, const std::string& data) {
  std::size_t sent = 0;
  while (sent < data.size()) {
    const ssize_t n = ::send(fd, data.data() + sent, data.size() - sent, MSG_NOSIGNAL);
    if (n <= 0) {
      if (n < 0 && errno == EINTR) continue;
      return;  // the browser went away
    }
    sent += static_cast<std::size_t>(n);
  }
}

void Respond(int fd, int code, const char* reason, const char* type, const std::string& body,
             bool head) {
  std::string response = fmt::format(
      "HTTP/1.1 {} {}\r\nContent-Type: {}\r\nContent-Length: {}\r\nCache-Control: no-store\r\n"
      "X-Content-Type-Options: nosniff\r\nConnection: close\r\n\r\n",
      code, reason, type, body.size());
  if (!head) response += body;
  SendAll(fd, response);
}

/** Answers one complete request (its header block in @p request). */
void Handle(int fd, const std::string& request, const fs::path& root) {
  const std::size_t line_end = request.find("\r\n");
  const std::string line = request.substr(0, line_end);
  const std::size_t sp1 = line.find(' ');
  const std::size_t sp2 = line.find(' ', sp1 == std::string::npos ? 0 : sp1 + 1);
  if (sp1 == std::string::npos || sp2 == std::string::npos) {
    Respond(fd, 400, "Bad Request", "text/plain", "bad request line\n", false);
    return;
  }
  const std::string method = line.substr(0, sp1);
  const std::string target = line.substr(sp1 + 1, sp2 - sp1 - 1);
  const bool head = method == "HEAD";
  if (method != "GET" && !head) {
    Respond(fd, 405, "Method Not Allowed", "text/plain", "only GET and HEAD\n", false);
    return;
  }
  const fs::path rel = TargetToRelative(target);
  const fs::path file = root / rel;
  std::error_code ec;
  if (rel.empty() || !fs::is_regular_file(file, ec)) {
    spdlog::debug("view: {} {} -> 404", method, target);
    Respond(fd, 404, "Not Found", "text/plain; charset=utf-8", "not found: " + target + "\n", head);
    return;
  }
  std::string body;
  try {
    body = ReadFileToString(file);
  } catch (const InputError& e) {
    Respond(fd, 500, "Internal Server Error", "text/plain", std::string(e.what()) + "\n", head);
    return;
  }
  spdlog::debug("view: {} {} -> 200 ({} bytes)", method, target, body.size());
  Respond(fd, 200, "OK", ContentType(file), body, head);
}

int Serve(const fs::path& dir, int port) {
  const int listener = ::socket(AF_INET, SOCK_STREAM, 0);
  RAMPART_THROW_IF(listener < 0, SourceLocation{"--port"}, "cannot open a socket: {}",
                   std::strerror(errno));
  const int one = 1;
  ::setsockopt(listener, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(port));
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);  // localhost only, never the network
  if (::bind(listener, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 ||
      ::listen(listener, 32) != 0) {
    const std::string why = std::strerror(errno);
    ::close(listener);
    RAMPART_THROW(SourceLocation{"--port"}, "cannot listen on 127.0.0.1:{}: {}", port, why);
  }
  socklen_t len = sizeof addr;
  ::getsockname(listener, reinterpret_cast<sockaddr*>(&addr), &len);
  const int actual = ntohs(addr.sin_port);

  struct sigaction sa {};
  sa.sa_handler = OnSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: poll returns on Ctrl-C
  struct sigaction old_int {
  }, old_term{};
  ::sigaction(SIGINT, &sa, &old_int);
  ::sigaction(SIGTERM, &sa, &old_term);
  g_stop = 0;

  std::printf("rampart view: serving %s at http://127.0.0.1:%d/ (Ctrl-C to stop)\n",
              dir.string().c_str(), actual);
  std::fflush(stdout);

  // several browser connections at once, some opened before they are used: poll them all and answer
  // each request as soon as its header block is complete
  struct Client {
    int fd;
    std::string buffer;
    int idle_ms;
  };
  std::vector<Client> clients;
  constexpr int kTickMs = 200;
  constexpr int kIdleLimitMs = 30000;
  constexpr std::size_t kMaxHeader = 64 * 1024;
  while (!g_stop) {
    std::vector<pollfd> fds;
    fds.push_back({listener, POLLIN, 0});
    for (const Client& c : clients) fds.push_back({c.fd, POLLIN, 0});
    const int ready = ::poll(fds.data(), fds.size(), kTickMs);
    if (ready < 0) {
      if (errno == EINTR) continue;
      break;
    }
    std::vector<Client> next;
    for (std::size_t i = 0; i < clients.size(); ++i) {
      Client& c = clients[i];
      bool done = false;
      if (fds[i + 1].revents & (POLLIN | POLLHUP | POLLERR)) {
        char buf[8192];
        const ssize_t n = ::recv(c.fd, buf, sizeof buf, 0);
        if (n <= 0) {
          done = true;
        } else {
          c.buffer.append(buf, static_cast<std::size_t>(n));
          c.idle_ms = 0;
          if (c.buffer.find("\r\n\r\n") != std::string::npos) {
            Handle(c.fd, c.buffer, dir);
            done = true;
          } else if (c.buffer.size() > kMaxHeader) {
            Respond(c.fd, 431, "Request Header Fields Too Large", "text/plain", "too large\n",
                    false);
            done = true;
          }
        }
      } else if ((c.idle_ms += kTickMs) > kIdleLimitMs) {
        done = true;
      }
      if (done) {
        ::close(c.fd);
      } else {
        next.push_back(std::move(c));
      }
    }
    clients = std::move(next);
    if (fds[0].revents & POLLIN) {
      const int fd = ::accept(listener, nullptr, nullptr);
      if (fd >= 0) clients.push_back({fd, {}, 0});
    }
  }
  for (const Client& c : clients) ::close(c.fd);
  ::close(listener);
  ::sigaction(SIGINT, &old_int, nullptr);
  ::sigaction(SIGTERM, &old_term, nullptr);
  std::printf("rampart view: stopped\n");
  return 0;
}

int View(const ViewArgs& a) {
  const fs::path dir(a.dir);
  if (!a.log.empty()) {
    const nlohmann::json log = viz::ReadMissionLog(a.log);
    viz::WriteViewerDirectory(dir, log, viz::FindViewerAssets());
    std::printf("rampart view: wrote the viewer for %s to %s\n", a.log.c_str(),
                dir.string().c_str());
    std::fflush(stdout);
  }
  RAMPART_THROW_IF(
      !fs::is_directory(dir), SourceLocation{dir.string()},
      "no such directory (write one with `rampart run … --out DIR` or `rampart view DIR "
      "--log mission.json`)");
  RAMPART_THROW_IF(!fs::is_regular_file(dir / "index.html"), SourceLocation{dir.string()},
                   "not a viewer directory: no index.html (write one with `rampart view DIR --log "
                   "mission.json`)");
  if (a.no_serve) return 0;
  return Serve(fs::canonical(dir), a.port);
}

}  // namespace

void AddViewCommands(CLI::App& app, Action* action) {
  auto args = std::make_shared<ViewArgs>();
  CLI::App* cmd =
      app.add_subcommand("view",
                         "Serve a mission viewer directory on localhost (127.0.0.1) and print its "
                         "address; Ctrl-C stops. "
                         "With --log, first write DIR as a viewer of that mission log.");
  cmd->add_option("dir", args->dir,
                  "Viewer directory (index.html, assets/, mission.json, mission.js)")
      ->required();
  cmd->add_option("--port", args->port, "TCP port on 127.0.0.1; 0 picks a free one")
      ->check(CLI::Range(0, 65535));
  cmd->add_option("--log", args->log,
                  "Write DIR from this mission.json (checked: format rampart-mission, version 1) "
                  "and the built web viewer");
  cmd->add_flag("--no-serve", args->no_serve, "Only write/check DIR, do not serve it");
  cmd->callback([action, args] { *action = [args] { return View(*args); }; });
}

}  // namespace rampart::cli
