#include "tin_io/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <exception>
#include <streambuf>
#include <string>
#include <system_error>
#include <vector>

#include "tin_io/errors.hpp"

namespace tin::io {
namespace {

std::string errno_text(int err) { return std::generic_category().message(err); }

// A streambuf over a POSIX file descriptor. std::ofstream cannot be used
// because the temporary must be created with O_EXCL (so two writers never
// share one) and must be fsync'ed, and neither is reachable through it.
class FdStreambuf : public std::streambuf {
 public:
  explicit FdStreambuf(int fd) : fd_(fd) { setp(buf_, buf_ + sizeof buf_); }

  // errno of the first failed write(), 0 if none.
  int error() const { return error_; }

 protected:
  int_type overflow(int_type c) override {
    if (!drain()) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }

  std::streamsize xsputn(const char* s, std::streamsize n) override {
    // Large blocks (the writers hand over ~1 MiB at a time) bypass the buffer.
    if (n >= static_cast<std::streamsize>(sizeof buf_)) {
      if (!drain() || !write_all(s, static_cast<std::size_t>(n))) return 0;
      return n;
    }
    return std::streambuf::xsputn(s, n);
  }

  int sync() override { return drain() ? 0 : -1; }

 private:
  bool drain() {
    const std::size_t n = static_cast<std::size_t>(pptr() - pbase());
    const bool ok = write_all(pbase(), n);
    setp(buf_, buf_ + sizeof buf_);
    return ok;
  }

  bool write_all(const char* p, std::size_t n) {
    if (error_ != 0) return false;
    while (n > 0) {
      const ssize_t w = ::write(fd_, p, n);
      if (w < 0) {
        if (errno == EINTR) continue;
        error_ = errno;
        return false;
      }
      p += w;
      n -= static_cast<std::size_t>(w);
      written_ += static_cast<std::size_t>(w);
    }
    start_writeback();
    return true;
  }

  // The file is fsync'ed before the rename; left to then, the disk writes of
  // a large output (500 MB for 10^7 points) all wait in that call, after the
  // last byte is made. Asking the kernel to start writing each 8 MiB as it
  // is written lets the disk work while the rest is made: the fsync of a
  // 500 MB file went from 0.23-0.28 s to under 0.02 here. Only a hint, so
  // its errors are not checked (the fsync reports any).
  void start_writeback() {
#if defined(__linux__)
    constexpr std::size_t kStep = std::size_t(8) << 20;
    if (written_ - writeback_from_ < kStep) return;
    (void)::sync_file_range(fd_, static_cast<off64_t>(writeback_from_), static_cast<off64_t>(written_ - writeback_from_),
                            SYNC_FILE_RANGE_WRITE);
    writeback_from_ = written_;
#endif
  }

  int fd_;
  int error_ = 0;
  std::size_t written_ = 0;         // Bytes written so far.
  std::size_t writeback_from_ = 0;  // Where the bytes not yet handed to writeback begin.
  char buf_[1 << 16];
};

// Owns the temporary file until it has been renamed: whatever path leaves the
// function early (error return, exception from fill) closes and removes it.
struct TempFile {
  std::filesystem::path path;
  int fd = -1;
  bool keep = false;

  TempFile() = default;
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  ~TempFile() {
    if (fd >= 0) ::close(fd);
    if (!keep && !path.empty()) ::unlink(path.c_str());
  }
};

// Distinguishes temporaries of several writes in flight in one process; the
// pid distinguishes processes. O_EXCL settles any remaining collision (e.g. a
// leftover from a killed process that had the same pid): try the next number.
std::atomic<unsigned long> temp_counter{0};

[[noreturn]] void fail(const std::filesystem::path& target, const std::string& reason) {
  throw WriteError(target.string() + ": " + reason);
}

void create_temp(const std::filesystem::path& target, TempFile& tmp) {
  const std::filesystem::path dir = target.parent_path();
  // Built by appending: `"." + std::string` trips a GCC 12 -Wrestrict false positive.
  std::string stem(1, '.');
  stem += target.filename().string();
  stem += ".tmp.";
  stem += std::to_string(::getpid());
  stem += '.';
  // Plain files get 0666 minus the umask, as std::ofstream would give them.
  mode_t mode = 0666;
  struct stat st {};
  const bool replacing = ::stat(target.c_str(), &st) == 0 && S_ISREG(st.st_mode);
  if (replacing) mode = st.st_mode & 07777;

  for (int attempt = 0;; ++attempt) {
    std::filesystem::path candidate = dir / (stem + std::to_string(temp_counter.fetch_add(1)));
    const int fd = ::open(candidate.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, mode);
    if (fd >= 0) {
      tmp.path = std::move(candidate);
      tmp.fd = fd;
      break;
    }
    const int err = errno;
    if ((err == EEXIST || err == EINTR) && attempt < 100) continue;
    fail(target, "cannot create temporary file '" + candidate.string() + "': " + errno_text(err));
  }
  // Keep the mode of the file being replaced; open() applied the umask.
  if (replacing) (void)::fchmod(tmp.fd, mode);
}

// Makes the rename durable. Best effort: the target has already been
// replaced, so a failure here is not reported as a failed write.
void sync_directory(const std::filesystem::path& target) {
  std::filesystem::path dir = target.parent_path();
  if (dir.empty()) dir = ".";
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  (void)::fsync(fd);
  ::close(fd);
}

void write_impl(const std::filesystem::path& path, const std::function<void(std::ostream&)>& fill) {
  if (path.empty() || !path.has_filename()) fail(path, "not a file name");

  TempFile tmp;
  create_temp(path, tmp);
  {
    FdStreambuf buf(tmp.fd);
    std::ostream os(&buf);
    fill(os);
    os.flush();
    if (buf.error() != 0) fail(path, "cannot write: " + errno_text(buf.error()));
    if (!os) fail(path, "cannot write: output stream failed");
  }
  if (::fsync(tmp.fd) != 0) fail(path, "cannot sync: " + errno_text(errno));
  const int fd = tmp.fd;
  tmp.fd = -1;
  // close() can report a deferred write error (e.g. on NFS).
  if (::close(fd) != 0) fail(path, "cannot close: " + errno_text(errno));

  std::error_code ec;
  std::filesystem::rename(tmp.path, path, ec);
  if (ec) fail(path, "cannot rename temporary file onto target: " + ec.message());
  tmp.keep = true;
  sync_directory(path);
}

// Owns the private directory of write_file_atomically_by_name until its
// files have been moved out.
struct TempDirectory {
  std::filesystem::path path;
  ~TempDirectory() {
    std::error_code ignored;
    if (!path.empty()) std::filesystem::remove_all(path, ignored);
  }
};

void sync_file(const std::filesystem::path& target, const std::filesystem::path& file) {
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) fail(target, "cannot open written file '" + file.string() + "': " + errno_text(errno));
  const bool synced = ::fsync(fd) == 0;
  const int err = errno;
  ::close(fd);
  if (!synced) fail(target, "cannot sync: " + errno_text(err));
}

void write_by_name_impl(const std::filesystem::path& path,
                        const std::function<void(const std::filesystem::path&)>& produce) {
  if (path.empty() || !path.has_filename()) fail(path, "not a file name");
  const std::filesystem::path dir = path.parent_path();
  std::string hidden(1, '.');  // Appended, as above, for GCC 12's -Wrestrict.
  hidden += path.filename().string();
  std::string pattern = (dir / hidden).string();
  pattern += ".tmp.";
  pattern += std::to_string(::getpid());
  pattern += ".XXXXXX";
  std::string buffer = pattern;
  if (::mkdtemp(buffer.data()) == nullptr)
    fail(path, "cannot create temporary directory '" + pattern + "': " + errno_text(errno));
  TempDirectory tmp{buffer};

  const std::filesystem::path main_file = tmp.path / path.filename();
  produce(main_file);
  std::error_code ec;
  if (!std::filesystem::is_regular_file(main_file, ec)) fail(path, "the writer created no file");

  std::vector<std::filesystem::path> side_files;
  for (const auto& entry : std::filesystem::directory_iterator(tmp.path, ec))
    if (entry.path() != main_file) side_files.push_back(entry.path());
  if (ec) fail(path, "cannot list temporary directory: " + ec.message());
  for (const auto& file : side_files) sync_file(path, file);
  sync_file(path, main_file);
  for (const auto& file : side_files) {
    std::filesystem::rename(file, (dir.empty() ? std::filesystem::path(".") : dir) / file.filename(), ec);
    if (ec) fail(path, "cannot rename temporary file '" + file.string() + "': " + ec.message());
  }
  std::filesystem::rename(main_file, path, ec);
  if (ec) fail(path, "cannot rename temporary file onto target: " + ec.message());
  sync_directory(path);
}

template <class F>
void translating_foreign_errors(const std::filesystem::path& path, F&& f) {
  try {
    f();
  } catch (const WriteError&) {
    throw;
  } catch (const ParseError&) {
    throw;
  } catch (const std::exception& e) {
    std::throw_with_nested(WriteError(path.string() + ": " + e.what()));
  } catch (...) {
    std::throw_with_nested(WriteError(path.string() + ": unknown exception while writing"));
  }
}

}  // namespace

void write_file_atomically_by_name(const std::filesystem::path& path,
                                   const std::function<void(const std::filesystem::path&)>& produce) {
  translating_foreign_errors(path, [&] { write_by_name_impl(path, produce); });
}

void write_file_atomically(const std::filesystem::path& path,
                           const std::function<void(std::ostream&)>& fill) {
  // The temporary is gone by the time a handler runs (TempFile unwinds first).
  translating_foreign_errors(path, [&] { write_impl(path, fill); });
}

}  // namespace tin::io
