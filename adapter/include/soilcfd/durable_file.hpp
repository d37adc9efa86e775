#pragma once
// Files that are either complete or absent after a crash, a kill or a full disk.
//
// A file is written under a temporary name in its own folder, flushed and synced, then
// renamed over its final name (atomic on POSIX file systems), and the folder is synced so
// that the rename itself survives a power cut. Every failure throws FileError naming the
// file and the operating system's reason (strerror), and leaves no temporary file behind.
#include <cstdint>
#include <stdexcept>
#include <string>

namespace soilcfd {

class FileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// FNV-1a, 64 bit: a checksum that catches truncation, random bytes and swapped files
// (not an adversary). Feed bytes in any number of pieces.
class Fnv1a64 {
 public:
  void update(const void* data, std::size_t bytes);
  std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = 0xcbf29ce484222325ULL;
};

// 16 lowercase hex digits, and back (false if `text` is not such a number).
std::string toHex(std::uint64_t value);
bool fromHex(const std::string& text, std::uint64_t& value);

struct FileDigest {
  long long bytes = 0;
  std::uint64_t checksum = 0;
};

// Size and checksum of a file or of text; FileError if the file cannot be read.
FileDigest digestFile(const std::string& path, const std::string& shownName);
FileDigest digestText(const std::string& text);

// The temporary name a file is written under before it is renamed into place.
std::string temporaryName(const std::string& path);

// Writes `text` to `path` durably (temporary name, fsync, rename, fsync of the folder).
// `shownName` is how messages name the file (e.g. demRestart/0.05.coupling).
void writeDurably(const std::string& path, const std::string& text, const std::string& shownName);

// A file another program wrote under `temporary`: synced, then renamed to `path`.
void commitDurably(const std::string& temporary, const std::string& path, const std::string& shownName);

// Syncs every file and folder under `folder` (and `folder` in its parent): what another
// program wrote there (the fields of a time directory) survives a power cut once this
// returns.
void syncTree(const std::string& folder, const std::string& shownName);

// Creates `folder` if needed and proves it takes a file (create, write a page, sync,
// delete): a read-only or full file system fails here, before anything is written.
void checkWritableFolder(const std::string& folder, const std::string& shownName);

// True when the file system holding `folder` has less than two pages left for this user:
// a write into it has most likely been cut short (a program that does not check its
// writes, such as LIGGGHTS' write_restart, then leaves a short file without a word).
bool fileSystemFull(const std::string& folder);

// Removes a file if it is there (errors ignored: used on the way out of a failure).
void removeIfPresent(const std::string& path);

// Removes a file durably: gone from the folder also after a power cut.
void removeDurably(const std::string& path, const std::string& shownName);

}  // namespace soilcfd
