#include "soilcfd/durable_file.hpp"

#include <dirent.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <vector>

namespace soilcfd {

namespace {

std::string reason(int err) { return std::strerror(err); }

[[noreturn]] void fail(const std::string& shownName, const std::string& what, int err) {
  throw FileError(shownName + ": " + what + " (" + reason(err) + ")");
}

std::string folderOf(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

// Writes all of `bytes`, retrying short writes; errno on failure.
bool writeAll(int fd, const char* data, std::size_t bytes) {
  while (bytes > 0) {
    const ssize_t n = ::write(fd, data, bytes);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    data += n;
    bytes -= static_cast<std::size_t>(n);
  }
  return true;
}

void syncFile(const std::string& path, const std::string& shownName) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) fail(shownName, "cannot open it to sync it", errno);
  if (::fsync(fd) != 0) {
    const int err = errno;
    ::close(fd);
    fail(shownName, "sync to disk failed", err);
  }
  ::close(fd);
}

// The rename is in the folder's entries: sync them too.
void syncFolder(const std::string& folder, const std::string& shownName) {
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) fail(shownName, "cannot open its folder to sync it", errno);
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  // Some file systems cannot sync a folder (EINVAL): the rename is then as durable as
  // they make it.
  if (rc != 0 && err != EINVAL) fail(shownName, "sync of its folder failed", err);
}

}  // namespace

void Fnv1a64::update(const void* data, std::size_t bytes) {
  const unsigned char* p = static_cast<const unsigned char*>(data);
  std::uint64_t h = hash_;
  for (std::size_t i = 0; i < bytes; ++i) {
    h ^= p[i];
    h *= 0x100000001b3ULL;
  }
  hash_ = h;
}

std::string toHex(std::uint64_t value) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(value));
  return text;
}

bool fromHex(const std::string& text, std::uint64_t& value) {
  if (text.size() != 16) return false;
  std::uint64_t v = 0;
  for (char c : text) {
    int digit;
    if (c >= '0' && c <= '9') digit = c - '0';
    else if (c >= 'a' && c <= 'f') digit = c - 'a' + 10;
    else return false;
    v = (v << 4) | static_cast<std::uint64_t>(digit);
  }
  value = v;
  return true;
}

FileDigest digestFile(const std::string& path, const std::string& shownName) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) fail(shownName, "cannot be read", errno);
  FileDigest d;
  Fnv1a64 hash;
  std::vector<char> buffer(1 << 16);
  for (;;) {
    const ssize_t n = ::read(fd, buffer.data(), buffer.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      ::close(fd);
      fail(shownName, "read failed", err);
    }
    if (n == 0) break;
    hash.update(buffer.data(), static_cast<std::size_t>(n));
    d.bytes += n;
  }
  ::close(fd);
  d.checksum = hash.value();
  return d;
}

FileDigest digestText(const std::string& text) {
  Fnv1a64 hash;
  hash.update(text.data(), text.size());
  return {static_cast<long long>(text.size()), hash.value()};
}

std::string temporaryName(const std::string& path) { return path + ".tmp"; }

void writeDurably(const std::string& path, const std::string& text, const std::string& shownName) {
  const std::string temporary = temporaryName(path);
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) fail(shownName, "cannot be written", errno);
  if (!writeAll(fd, text.data(), text.size()) || ::fsync(fd) != 0) {
    const int err = errno;
    ::close(fd);
    ::unlink(temporary.c_str());
    fail(shownName, "write failed", err);
  }
  if (::close(fd) != 0) {
    const int err = errno;
    ::unlink(temporary.c_str());
    fail(shownName, "write failed", err);
  }
  if (::rename(temporary.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(temporary.c_str());
    fail(shownName, "cannot be renamed into place", err);
  }
  syncFolder(folderOf(path), shownName);
}

void commitDurably(const std::string& temporary, const std::string& path, const std::string& shownName) {
  try {
    syncFile(temporary, shownName);
  } catch (const FileError&) {
    ::unlink(temporary.c_str());
    throw;
  }
  if (::rename(temporary.c_str(), path.c_str()) != 0) {
    const int err = errno;
    ::unlink(temporary.c_str());
    fail(shownName, "cannot be renamed into place", err);
  }
  syncFolder(folderOf(path), shownName);
}

void syncTree(const std::string& folder, const std::string& shownName) {
  DIR* dir = ::opendir(folder.c_str());
  if (!dir) fail(shownName, "cannot open it to sync it", errno);
  std::vector<std::string> entries;
  while (const dirent* e = ::readdir(dir)) {
    const std::string name = e->d_name;
    if (name != "." && name != "..") entries.push_back(name);
  }
  ::closedir(dir);
  for (const std::string& name : entries) {
    const std::string path = folder + "/" + name;
    struct stat st;
    if (::lstat(path.c_str(), &st) != 0) fail(shownName + name, "cannot be read", errno);
    if (S_ISDIR(st.st_mode)) syncTree(path, shownName + name + "/");
    else if (S_ISREG(st.st_mode)) syncFile(path, shownName + name);
  }
  syncFolder(folder, shownName);
  syncFolder(folderOf(folder), shownName);
}

void checkWritableFolder(const std::string& folder, const std::string& shownName) {
  if (::mkdir(folder.c_str(), 0755) != 0 && errno != EEXIST) {
    fail(shownName, "the folder cannot be created", errno);
  }
  const std::string probe = folder + "/.write-probe";
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0) fail(shownName, "the folder does not take a file", errno);
  const std::vector<char> page(4096, '\0');
  const bool ok = writeAll(fd, page.data(), page.size()) && ::fsync(fd) == 0;
  const int err = errno;
  ::close(fd);
  ::unlink(probe.c_str());
  if (!ok) fail(shownName, "the folder does not take a file", err);
}

bool fileSystemFull(const std::string& folder) {
  struct statvfs fs;
  if (::statvfs(folder.c_str(), &fs) != 0) return false;
  // root may use the blocks reserved for it; others only the available ones
  const unsigned long long blocks = ::geteuid() == 0 ? fs.f_bfree : fs.f_bavail;
  return blocks * fs.f_frsize < 2 * 4096ULL;
}

void removeIfPresent(const std::string& path) { ::unlink(path.c_str()); }

void removeDurably(const std::string& path, const std::string& shownName) {
  if (::unlink(path.c_str()) != 0) {
    if (errno == ENOENT) return;
    fail(shownName, "cannot be removed", errno);
  }
  syncFolder(folderOf(path), shownName);
}

}  // namespace soilcfd
