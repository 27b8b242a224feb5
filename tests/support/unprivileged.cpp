#include "tests/support/unprivileged.h"

#include <grp.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <exception>

namespace easel::test {
namespace {

constexpr uid_t kNobody = 65534;

void writeAll(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n <= 0) return;
    done += std::size_t(n);
  }
}

// In the child: drop privileges (unless already unprivileged), run, report, _exit.
[[noreturn]] void childMain(int fd, const std::function<std::string()>& check) {
  if (::geteuid() == 0) {
    if (::setgroups(0, nullptr) != 0 || ::setresgid(kNobody, kNobody, kNobody) != 0 ||
        ::setresuid(kNobody, kNobody, kNobody) != 0) {
      writeAll(fd, std::string("N") + "cannot drop to uid 65534: " + std::strerror(errno));
      ::_exit(0);
    }
  }
  std::string out;
  try {
    out = "R" + check();
  } catch (const std::exception& e) {
    out = std::string("R(child failed) exception: ") + e.what();
  } catch (...) {
    out = "R(child failed) unknown exception";
  }
  writeAll(fd, out);
  ::_exit(0);
}

}  // namespace

UnprivilegedResult runUnprivileged(const std::function<std::string()>& check) {
  int fds[2];
  if (::pipe(fds) != 0) return {false, std::string("pipe: ") + std::strerror(errno)};
  const pid_t pid = ::fork();
  if (pid < 0) return {false, std::string("fork: ") + std::strerror(errno)};
  if (pid == 0) {
    ::close(fds[0]);
    childMain(fds[1], check);
  }
  ::close(fds[1]);
  std::string text;
  char buf[4096];
  for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) > 0;) text.append(buf, std::size_t(n));
  ::close(fds[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  if (text.empty())
    return {true, "(child failed) no result; wait status " + std::to_string(status)};
  return {text[0] == 'R', text.substr(1)};
}

}  // namespace easel::test
