// The output helper of cli/output.hpp: temp file + rename in the target's
// directory (POSIX rename is atomic within one file system), every write,
// flush and close checked.
#include "output.hpp"

#include <crp/error.hpp>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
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

// True when `path` names something other than a regular file (a device, a
// pipe): it is written in place, because it cannot be replaced by a rename.
bool write_in_place(const std::string& path) {
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  return !ec && fs::exists(st) && !fs::is_regular_file(st);
}

// PATH's temporary sibling: same directory, same extension.
std::string temp_for(const std::string& path) {
  const fs::path p(path);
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

void commit(const std::string& tmp, const std::string& path) {
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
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
  if (write_in_place(path)) return put(path, path, text, false);
  const std::string tmp = temp_for(path);
  put(tmp, path, text, true);
  commit(tmp, path);
}

void write_outputs(const std::vector<std::pair<std::string, std::string>>& files) {
  std::vector<std::pair<std::string, std::string>> staged;  // (tmp, path)
  auto discard = [&](std::size_t from) {
    for (std::size_t j = from; j < staged.size(); ++j) std::remove(staged[j].first.c_str());
  };
  try {
    for (const auto& [path, text] : files) {
      if (is_stdout(path)) throw UsageError("'-' (stdout) is not allowed for this output");
      if (write_in_place(path)) {
        staged.emplace_back("", path);
        continue;  // written in the commit loop below
      }
      staged.emplace_back(temp_for(path), path);
      put(staged.back().first, path, text, true);
    }
  } catch (...) {
    discard(0);
    throw;
  }
  for (std::size_t i = 0; i < staged.size(); ++i) {
    try {
      if (staged[i].first.empty()) put(staged[i].second, staged[i].second, files[i].second, false);
      else commit(staged[i].first, staged[i].second);
    } catch (...) {
      discard(i + 1);
      throw;
    }
  }
}

void write_rendered(const std::string& path, const std::function<void(const std::string& tmp)>& render) {
  if (is_stdout(path)) throw UsageError("'-' (stdout) is not allowed for a drawing; give a file name");
  if (write_in_place(path)) return render(path);
  const std::string tmp = temp_for(path);
  try {
    render(tmp);
  } catch (...) {
    std::remove(tmp.c_str());
    throw;
  }
  std::error_code ec;
  if (!fs::exists(tmp, ec)) fail(path, "the renderer wrote nothing");
  commit(tmp, path);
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
