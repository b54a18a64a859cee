#include "gl_tools.h"

#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "commands.h"

extern char** environ;

namespace fx9_tools {

namespace {

volatile sig_atomic_t g_child = 0;

// A signal sent to the front end (kill, a supervisor, pkill -f "fx9 view ...") is meant for the
// command; the terminal's ^C reaches both processes, and the command decides what it does.
void pass_on(int sig) {
  if (g_child > 0) kill(pid_t(g_child), sig);
}

constexpr int kPassedOn[] = {SIGINT, SIGTERM, SIGHUP, SIGQUIT};

std::vector<std::filesystem::path> gl_tools_candidates() {
  std::error_code ec;
  std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return {};
  // A build tree keeps both executables in tools/; an installed tree has fx9 in bin/ and the GL
  // tools in libexec/fx9/ (the relative path from CMake's install directories).
  return {exe.parent_path() / "fx9-gl",
          (exe.parent_path() / FX9_GL_TOOLS_FROM_BINDIR / "fx9-gl").lexically_normal()};
}

}  // namespace

const GlCommand* find_gl_command(const char* name) {
  for (const GlCommand& c : kGlCommands)
    if (std::strcmp(c.name, name) == 0) return &c;
  return nullptr;
}

int run_gl_tools(int argc, char** argv) {
  std::string command = std::string("fx9 ") + argv[1];
  std::string path, looked;
  for (const std::filesystem::path& p : gl_tools_candidates()) {
    if (access(p.c_str(), X_OK) == 0) {
      path = p.string();
      break;
    }
    looked += (looked.empty() ? "" : ", ") + p.string();
  }
  if (path.empty())
    return fail(command + " draws with OpenGL, in fx9's GL tools, which are not installed (no " +
                (looked.empty() ? std::string("fx9-gl") : looked) +
                "): install the Debian package fx9-gl, or build the fx9-gl target");

  // The signals are blocked until the child's pid is known, so none is lost in between; the
  // child starts with the mask the front end had.
  sigset_t passed, old;
  sigemptyset(&passed);
  for (int sig : kPassedOn) sigaddset(&passed, sig);
  sigprocmask(SIG_BLOCK, &passed, &old);
  struct sigaction action {};
  action.sa_handler = pass_on;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;
  for (int sig : kPassedOn) sigaction(sig, &action, nullptr);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  posix_spawnattr_setsigmask(&attr, &old);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK);
  std::vector<char*> args(argv, argv + argc);
  args.push_back(nullptr);
  pid_t pid = 0;
  int err = posix_spawn(&pid, path.c_str(), nullptr, &attr, args.data(), environ);
  posix_spawnattr_destroy(&attr);
  if (err != 0) {
    sigprocmask(SIG_SETMASK, &old, nullptr);
    return fail(command + ": cannot start " + path + ": " + std::strerror(err));
  }
  g_child = pid;
  sigprocmask(SIG_SETMASK, &old, nullptr);
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFSIGNALED(status)) {
    // Die of the same signal, so that a shell or a test sees what the command died of; the
    // command wrote its own core file if there was one to write.
    int sig = WTERMSIG(status);
    struct rlimit no_core {};
    setrlimit(RLIMIT_CORE, &no_core);
    signal(sig, SIG_DFL);
    sigset_t one;
    sigemptyset(&one);
    sigaddset(&one, sig);
    sigprocmask(SIG_UNBLOCK, &one, nullptr);
    raise(sig);
    return 128 + sig;
  }
  int code = WIFEXITED(status) ? WEXITSTATUS(status) : 1;
  // 127: the dynamic loader could not start it (its message, above, names the library); the GL
  // tools themselves exit 0, 1 or 2.
  if (code == 127)
    return fail(command + " could not start " + path +
                ": a library it needs is missing (the loader's message above names it); the GL "
                "tools need OpenGL (libgl1, libosmesa6, libegl1) and the libraries of the fx9-gl "
                "package");
  return code;
}

}  // namespace fx9_tools
