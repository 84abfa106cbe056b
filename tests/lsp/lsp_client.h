// A scripted LSP client for the tests: starts the real mcl-lsp with pipes, frames messages,
// and waits for answers and notifications with a time limit so that a hung server fails a test
// instead of hanging it.
#pragma once
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <functional>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

namespace mcl::test {

class LspClient {
 public:
  using Json = nlohmann::json;

  explicit LspClient(std::vector<std::string> args = {}) {
    int toChild[2], fromChild[2];
    if (::pipe(toChild) != 0 || ::pipe(fromChild) != 0) throw std::runtime_error("pipe failed");
    pid_ = ::fork();
    if (pid_ == 0) {
      ::dup2(toChild[0], 0);
      ::dup2(fromChild[1], 1);
      // The server's log goes to $MCL_LSP_TEST_LOG when set (for debugging a failing test).
      const char* log = ::getenv("MCL_LSP_TEST_LOG");
      int err = ::open(log ? log : "/dev/null", O_WRONLY | O_CREAT | O_APPEND, 0644);
      ::dup2(err, 2);
      ::close(toChild[1]);
      ::close(fromChild[0]);
      std::vector<char*> argv{const_cast<char*>(MCL_LSP_BINARY)};
      for (auto& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      ::execv(MCL_LSP_BINARY, argv.data());
      ::_exit(127);
    }
    ::close(toChild[0]);
    ::close(fromChild[1]);
    in_ = toChild[1];
    out_ = fromChild[0];
    ::signal(SIGPIPE, SIG_IGN);  // writing to a server that died must fail a check, not the run
  }
  ~LspClient() {
    if (in_ >= 0) ::close(in_);
    if (pid_ > 0 && !exited_) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
    if (out_ >= 0) ::close(out_);
  }
  LspClient(const LspClient&) = delete;
  LspClient& operator=(const LspClient&) = delete;

  pid_t pid() const { return pid_; }

  bool sendRaw(const std::string& bytes) {
    std::size_t done = 0;
    while (done < bytes.size()) {
      // Read while writing: a server blocked on a full output pipe would never read its input.
      pollfd fds[2] = {{in_, POLLOUT, 0}, {out_, POLLIN, 0}};
      if (::poll(fds, 2, 10000) <= 0) return false;
      if (fds[1].revents & POLLIN) readSome(0);
      if (!(fds[0].revents & POLLOUT)) {
        if (fds[0].revents & (POLLERR | POLLHUP)) return false;
        continue;
      }
      std::size_t chunk = std::min<std::size_t>(bytes.size() - done, 4096);
      ssize_t n = ::write(in_, bytes.data() + done, chunk);
      if (n <= 0) return false;
      done += static_cast<std::size_t>(n);
    }
    return true;
  }
  bool send(const Json& message) {
    std::string body = message.dump();
    return sendRaw("Content-Length: " + std::to_string(body.size()) + "\r\n\r\n" + body);
  }
  int sendRequest(const std::string& method, Json params) {
    int id = ++nextId_;
    send(Json{{"jsonrpc", "2.0"}, {"id", id}, {"method", method}, {"params", std::move(params)}});
    return id;
  }
  void notify(const std::string& method, Json params) {
    send(Json{{"jsonrpc", "2.0"}, {"method", method}, {"params", std::move(params)}});
  }
  // The whole response message (with "result" or "error"); null Json on timeout.
  Json call(const std::string& method, Json params, int timeoutMs = 10000) {
    int id = sendRequest(method, std::move(params));
    return waitResponse(id, timeoutMs);
  }
  Json waitResponse(const Json& id, int timeoutMs = 10000) {
    auto found = waitFor([&](const Json& m) { return m.contains("id") && m["id"] == id && !m.contains("method"); },
                         timeoutMs);
    return found ? *found : Json();
  }
  Json result(const std::string& method, Json params) {
    Json response = call(method, std::move(params));
    if (!response.contains("result"))
      throw std::runtime_error(method + " failed: " + response.dump() + (alive() ? "" : " (the server has ended)"));
    return response["result"];
  }

  // Messages seen but not yet taken by a waitFor().
  std::vector<Json> received;

  // Reads until a message satisfying `match` arrives (earlier unmatched ones stay in `received`).
  std::optional<Json> waitFor(const std::function<bool(const Json&)>& match, int timeoutMs = 10000) {
    for (auto it = received.begin(); it != received.end(); ++it)
      if (match(*it)) {
        Json m = *it;
        received.erase(it);
        return m;
      }
    auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeoutMs);
    for (;;) {
      while (auto message = takeBuffered()) {
        if (match(*message)) return message;
        received.push_back(std::move(*message));
      }
      auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
      if (left.count() <= 0) return std::nullopt;
      if (!readSome(static_cast<int>(left.count()))) return std::nullopt;
    }
  }
  std::optional<Json> waitNotification(const std::string& method, int timeoutMs = 10000) {
    return waitFor([&](const Json& m) { return m.value("method", "") == method && !m.contains("id"); }, timeoutMs);
  }
  // The next publishDiagnostics for `uri`.
  std::optional<Json> waitDiagnostics(const std::string& uri, int timeoutMs = 10000) {
    return waitFor([&](const Json& m) {
      return m.value("method", "") == "textDocument/publishDiagnostics" && m["params"].value("uri", "") == uri;
    }, timeoutMs);
  }

  Json initialize(Json capabilities = Json::object()) {
    Json r = result("initialize", Json{{"processId", nullptr}, {"rootUri", nullptr}, {"capabilities", capabilities}});
    notify("initialized", Json::object());
    return r;
  }
  void open(const std::string& uri, const std::string& text, int version = 1) {
    notify("textDocument/didOpen",
           Json{{"textDocument", {{"uri", uri}, {"languageId", "mcl"}, {"version", version}, {"text", text}}}});
  }

  // Closes the server's input and waits for it to end; the exit status, or -1 on timeout.
  int finish(int timeoutMs = 10000) {
    ::close(in_);
    in_ = -1;
    return waitExit(timeoutMs);
  }
  int waitExit(int timeoutMs = 10000) {
    auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeoutMs);
    while (std::chrono::steady_clock::now() < deadline) {
      int status = 0;
      pid_t r = ::waitpid(pid_, &status, WNOHANG);
      if (r == pid_) {
        exited_ = true;
        return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
      }
      // Keep draining output so that the server never blocks on a full pipe.
      readSome(10);
    }
    return -1;
  }
  bool alive() {
    if (exited_) return false;
    int status = 0;
    if (::waitpid(pid_, &status, WNOHANG) == pid_) exited_ = true;
    return !exited_;
  }
  // Resident memory of the server in KiB (Linux /proc).
  long residentKiB() const {
    std::ifstream status("/proc/" + std::to_string(pid_) + "/status");
    std::string line;
    while (std::getline(status, line))
      if (line.rfind("VmRSS:", 0) == 0) return std::stol(line.substr(6));
    return -1;
  }

 private:
  bool readSome(int timeoutMs) {
    pollfd p{out_, POLLIN, 0};
    if (::poll(&p, 1, timeoutMs) <= 0) return false;
    char chunk[65536];
    ssize_t n = ::read(out_, chunk, sizeof chunk);
    if (n <= 0) return false;
    buffer_.append(chunk, static_cast<std::size_t>(n));
    return true;
  }
  std::optional<Json> takeBuffered() {
    std::size_t headerEnd = buffer_.find("\r\n\r\n");
    if (headerEnd == std::string::npos) return std::nullopt;
    std::size_t at = buffer_.find("Content-Length: ");
    if (at == std::string::npos || at > headerEnd) throw std::runtime_error("server sent a frame without Content-Length");
    std::size_t length = std::stoul(buffer_.substr(at + 16, headerEnd - at - 16));
    if (buffer_.size() < headerEnd + 4 + length) return std::nullopt;
    Json message = Json::parse(buffer_.substr(headerEnd + 4, length), nullptr, false);
    if (message.is_discarded())
      throw std::runtime_error("server sent a body that is not JSON: " + buffer_.substr(0, std::min<std::size_t>(buffer_.size(), 300)));
    buffer_.erase(0, headerEnd + 4 + length);
    return message;
  }

  pid_t pid_ = -1;
  int in_ = -1, out_ = -1;
  bool exited_ = false;
  int nextId_ = 0;
  std::string buffer_;
};

// `mcl-lsp --check FILE` as a process: what it printed (stdout and stderr) and its exit status.
struct CheckRun {
  std::string output;
  int status = -1;
};
inline CheckRun runCheck(const std::string& file) {
  const std::string command = "'" MCL_LSP_BINARY "' --check '" + file + "' 2>&1";
  CheckRun run;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return run;
  char buffer[4096];
  while (std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) run.output.append(buffer, n);
  const int status = ::pclose(pipe);
  run.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

}  // namespace mcl::test
