// The output helper of cli/output.hpp (docs/formats.md, "Outputs are
// atomic"): temp file + rename in the target's directory (POSIX rename is
// atomic within one file system) for a regular file or a new path; a
// symbolic link is followed to its target, which is replaced in its own
// directory while the link stays; a device or FIFO is written in place.
// Every write, flush and close is checked.
#include "output.hpp"

#include <crp/error.hpp>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <sys/stat.h>
#include <system_error>
#include <fcntl.h>
#include <unistd.h>

namespace crp::cli {
namespace {

namespace fs = std::filesystem;

[[noreturn]] void fail(const std::string& path, const std::string& why) {
  throw InputError(path + ": cannot write output file (" + why + ")");
}

bool is_stdout(const std::string& path) { return path.empty() || path == "-"; }

// Where a write to `path` lands. A symbolic link is followed along its
// chain (a relative target is relative to the link's directory), so that the
// file replaced is the link's target and the link itself is kept; a dangling
// link names the new file it points to.
struct Target {
  std::string file;       // the path actually written or replaced
  bool in_place = false;  // a device, FIFO or other non-regular file: opened and written as is
  bool exists = false;    // a regular file already there (its permissions are kept)
  mode_t mode = 0;
};

Target target_of(const std::string& path) {
  fs::path p(path);
  for (int hop = 0;; ++hop) {
    std::error_code ec;
    if (!fs::is_symlink(fs::symlink_status(p, ec))) break;
    if (hop == 40) fail(path, "too many levels of symbolic links");
    const fs::path to = fs::read_symlink(p, ec);
    if (ec) fail(path, "cannot read symbolic link: " + ec.message());
    p = to.is_absolute() ? to : p.parent_path() / to;
  }
  Target t;
  t.file = p.string();
  struct stat st {};
  if (::stat(t.file.c_str(), &st) == 0) {
    t.in_place = !S_ISREG(st.st_mode);
    t.exists = S_ISREG(st.st_mode);
    t.mode = st.st_mode & 07777;
  }
  return t;
}

// The target's temporary sibling: same directory, same extension.
std::string temp_for(const Target& t) {
  const fs::path p(t.file);
  const std::string name = p.stem().string() + ".tmp-crp-" + std::to_string(::getpid()) + p.extension().string();
  return (p.parent_path() / name).string();
}

// Writes `text` to `file`; on any failure removes `file` if `remove_on_error`
// and throws naming `path`.
void put(const std::string& file, const std::string& path, const std::string& text, bool remove_on_error) {
  std::FILE* f = std::fopen(file.c_str(), "wb");
  if (!f) fail(path, std::strerror(errno));
  const bool wrote = std::fwrite(text.data(), 1, text.size(), f) == text.size() && std::fflush(f) == 0;
  const int err = errno;
  const bool closed = std::fclose(f) == 0;
  if (wrote && closed) return;
  const std::string why = std::strerror(wrote ? errno : err);
  if (remove_on_error) std::remove(file.c_str());
  fail(path, why);
}

// Renames the staged `tmp` onto the target (keeping an existing file's
// permissions); errors name `path`, the name the user gave.
void commit(const std::string& tmp, const Target& t, const std::string& path) {
  if (t.exists) ::chmod(tmp.c_str(), t.mode);
  if (std::rename(tmp.c_str(), t.file.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    fail(path, "rename failed: " + why);
  }
}

}  // namespace

void make_directories(const std::string& dir) {
  if (dir.empty()) return;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw InputError(dir + ": cannot create directory (" + ec.message() + ")");
}

void check_stdout() {
  std::cout.flush();
  if (!std::cout) throw InputError("<stdout>: cannot write output (write error)");
}

void write_output(const std::string& path, const std::string& text) {
  if (is_stdout(path)) {
    std::cout << text;
    check_stdout();
    return;
  }
  const Target t = target_of(path);
  if (t.in_place) return put(t.file, path, text, false);
  const std::string tmp = temp_for(t);
  put(tmp, path, text, true);
  commit(tmp, t, path);
}

void write_outputs(const std::vector<std::pair<std::string, std::string>>& files) {
  struct Staged {
    std::string tmp;  // "" for a target written in place
    Target target;
  };
  std::vector<Staged> staged;
  auto discard = [&](std::size_t from) {
    for (std::size_t j = from; j < staged.size(); ++j)
      if (!staged[j].tmp.empty()) std::remove(staged[j].tmp.c_str());
  };
  try {
    for (const auto& [path, text] : files) {
      if (is_stdout(path)) throw UsageError("'-' (stdout) is not allowed for this output");
      const Target t = target_of(path);
      if (t.in_place) {
        staged.push_back({"", t});
        continue;  // written in the commit loop below
      }
      staged.push_back({temp_for(t), t});
      put(staged.back().tmp, path, text, true);
    }
  } catch (...) {
    discard(0);
    throw;
  }
  for (std::size_t i = 0; i < staged.size(); ++i) {
    try {
      const std::string& path = files[i].first;
      if (staged[i].tmp.empty()) put(staged[i].target.file, path, files[i].second, false);
      else commit(staged[i].tmp, staged[i].target, path);
    } catch (...) {
      discard(i + 1);
      throw;
    }
  }
}

void write_rendered(const std::string& path, const std::function<void(const std::string& tmp)>& render) {
  if (is_stdout(path)) throw UsageError("'-' (stdout) is not allowed for a drawing; give a file name");
  const Target t = target_of(path);
  if (t.in_place) return render(t.file);
  const std::string tmp = temp_for(t);
  try {
    render(tmp);
  } catch (...) {
    std::remove(tmp.c_str());
    throw;
  }
  std::error_code ec;
  if (!fs::exists(tmp, ec)) fail(path, "the renderer wrote nothing");
  commit(tmp, t, path);
}

void append_line(const std::string& path, const std::string& line) {
  const std::string text = line + "\n";
  const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) fail(path, std::strerror(errno));
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t w = ::write(fd, text.data() + done, text.size() - done);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) {
      const std::string why = std::strerror(errno);
      ::close(fd);
      fail(path, why);
    }
    done += static_cast<std::size_t>(w);
  }
  if (::close(fd) != 0) fail(path, std::strerror(errno));
}

}  // namespace crp::cli
