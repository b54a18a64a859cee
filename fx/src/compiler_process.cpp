#include "compiler_process.h"

#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <algorithm>
#include <atomic>
#include <mutex>
#include <thread>
#include <vector>
#include <nlohmann/json.hpp>

namespace fx {

namespace {

// Frames: a 4-byte length, then that many bytes of JSON.
bool send_all(int fd, const char* p, size_t n) {
  while (n > 0) {
    ssize_t k = send(fd, p, n, MSG_NOSIGNAL);  // a dead peer is an error, not SIGPIPE
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return false;
    p += k;
    n -= size_t(k);
  }
  return true;
}

bool recv_all(int fd, char* p, size_t n) {
  while (n > 0) {
    ssize_t k = recv(fd, p, n, 0);
    if (k < 0 && errno == EINTR) continue;
    if (k <= 0) return false;
    p += k;
    n -= size_t(k);
  }
  return true;
}

bool write_frame(int fd, const std::string& s) {
  uint32_t n = uint32_t(s.size());
  return send_all(fd, reinterpret_cast<const char*>(&n), 4) && send_all(fd, s.data(), s.size());
}

bool read_frame(int fd, std::string& s) {
  uint32_t n = 0;
  if (!recv_all(fd, reinterpret_cast<char*>(&n), 4) || n > (256u << 20)) return false;
  s.resize(n);
  return recv_all(fd, s.data(), n);
}

[[noreturn]] void serve(int fd) {
  // Die of the signal itself: crash handlers inherited from the host (a sanitizer's, a
  // fuzzer's, an application's) must not report the compiler's crash as the host's.
  for (int sig : {SIGSEGV, SIGBUS, SIGABRT, SIGFPE, SIGILL, SIGALRM}) signal(sig, SIG_DFL);
  std::string request;
  while (read_frame(fd, request)) {
    nlohmann::json q = nlohmann::json::parse(request, nullptr, false);
    if (q.is_discarded()) break;
    alarm(60);  // a compile that hangs is killed like one that crashes
    RawCompile r = compile_hlsl_raw(q.at("text"), q.at("entry"), Stage(q.at("stage").get<int>()), q.at("validate"),
                                    q.value("lines", false));
    alarm(0);
    nlohmann::json a = {{"parsed", r.parsed},       {"linked", r.linked},       {"shader_log", r.shader_log},
                        {"program_log", r.program_log}, {"build_log", r.build_log}, {"validation", r.validation},
                        {"spirv", r.spirv}};
    if (!write_frame(fd, a.dump())) break;
  }
  _exit(0);  // no static destructors or atexit handlers of the host in here
}

class CompilerProcess {
 public:
  ~CompilerProcess() { stop(); }

  std::optional<RawCompile> compile(const std::string& text, const std::string& entry, Stage stage, bool validate,
                                    bool debug_lines, std::string& why) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (pid_ < 0 && !start(why)) return std::nullopt;
    nlohmann::json q = {
        {"text", text}, {"entry", entry}, {"stage", int(stage)}, {"validate", validate}, {"lines", debug_lines}};
    std::string answer;
    if (!write_frame(fd_, q.dump()) || !read_frame(fd_, answer)) {
      int status = 0;
      close(fd_);
      fd_ = -1;
      while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
      }
      pid_ = -1;
      why = WIFSIGNALED(status) ? "signal " + std::to_string(WTERMSIG(status))
                                : "exit status " + std::to_string(WEXITSTATUS(status));
      return std::nullopt;
    }
    nlohmann::json a = nlohmann::json::parse(answer, nullptr, false);
    if (a.is_discarded()) {
      why = "an unreadable answer";
      return std::nullopt;
    }
    RawCompile r;
    r.parsed = a.at("parsed");
    r.linked = a.at("linked");
    r.shader_log = a.at("shader_log");
    r.program_log = a.at("program_log");
    r.build_log = a.at("build_log");
    r.validation = a.at("validation");
    r.spirv = a.at("spirv").get<std::vector<uint32_t>>();
    return r;
  }

 private:
  bool start(std::string& why) {
    warm_up_hlsl_compiler();  // the child inherits glslang's built-in tables
    int fds[2];
    if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0) {
      why = std::string("socketpair failed: ") + std::strerror(errno);
      return false;
    }
    pid_t pid = fork();
    if (pid < 0) {
      why = std::string("fork failed: ") + std::strerror(errno);
      close(fds[0]);
      close(fds[1]);
      return false;
    }
    if (pid == 0) {
      // Keep only this process's socket: an inherited end of another compiler process's
      // socket would keep that one from seeing end of file when the host closes it.
      int fd = fds[1];
      if (fd != 3) {
        dup2(fd, 3);
        fd = 3;
      }
      close_range(4, ~0u, 0);
      serve(fd);
    }
    close(fds[1]);
    pid_ = pid;
    fd_ = fds[0];
    return true;
  }

  void stop() {
    if (pid_ < 0) return;
    close(fd_);  // the child sees end of file and exits
    int status = 0;
    while (waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
  }

  std::mutex mutex_;
  pid_t pid_ = -1;
  int fd_ = -1;
};

}  // namespace

std::optional<RawCompile> compile_in_compiler_process(const std::string& text, const std::string& entry,
                                                      Stage stage, bool validate, std::string& why,
                                                      bool debug_lines) {
  // One compiler process per core, so threads compiling different effects (fx9 check -j) run
  // in parallel; each process serves one request at a time. A process starts on first use.
  static const size_t kProcesses = std::max(1u, std::thread::hardware_concurrency());
  static std::vector<CompilerProcess> pool(kProcesses);
  static std::atomic<size_t> next{0};
  return pool[next++ % kProcesses].compile(text, entry, stage, validate, debug_lines, why);
}

}  // namespace fx
