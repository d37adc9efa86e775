/* ----------------------------------------------------------------------
   soilcfd - LIGGGHTS' screen in the coupled session (liggghts_screen.h)
------------------------------------------------------------------------- */

#include "liggghts_screen.h"

#include <sys/stat.h>
#include <sys/types.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>

namespace {

struct Screen {
  bool forward = false;
  std::string pending;  // output not yet ended by a newline
  std::string activity = "starting";
  std::string (*command)() = nullptr;
  bool headerShown = false;
};
Screen gScreen;

bool startsWith(const std::string &s, const char *prefix) { return s.compare(0, std::strlen(prefix), prefix) == 0; }

// Started by mpirun: read before main, because MPI_Init of a process started alone sets
// the same variables.
const bool gStartedByMpirun = std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMIX_RANK");

// stdout and stderr are one file (a terminal, or `> log 2>&1`): a line written to both
// would be seen twice. Under mpirun each rank's two streams are pipes that end on the
// same terminal or file: counted as one.
bool stdoutIsStderr() {
  if (gStartedByMpirun) return true;
  struct stat out, err;
  if (fstat(STDOUT_FILENO, &out) != 0 || fstat(STDERR_FILENO, &err) != 0) return false;
  return out.st_dev == err.st_dev && out.st_ino == err.st_ino;
}

// The fix couple/soil prints its own errors to stderr whenever the screen is not stdout
// (its messages start with its command, "fix ID all couple/soil ..."): not again.
bool printedByTheFix(const std::string &line) {
  std::string::size_type text = line.find(": ");
  if (text == std::string::npos) return false;
  text += 2;
  return line.compare(text, 4, "fix ") == 0 && line.find(" couple/soil", text) != std::string::npos;
}

void showError(const std::string &line) {
  std::fflush(stdout);
  const bool same = stdoutIsStderr();
  // Also in a log that stdout goes to, quiet run or not
  if (!same) {
    std::fputs(line.c_str(), stdout);
    std::fflush(stdout);
  }
  if (printedByTheFix(line)) return;
  if (!gScreen.headerShown) {
    std::string command = gScreen.command ? gScreen.command() : std::string();
    while (!command.empty() && (command.back() == '\n' || command.back() == ' ')) command.pop_back();
    if (!command.empty()) command = " (command: " + command + ")";
    std::fprintf(stderr, "LIGGGHTS stopped while %s%s:\n", gScreen.activity.c_str(), command.c_str());
    gScreen.headerShown = true;
  }
  std::fprintf(stderr, "  %s", line.c_str());
  std::fflush(stderr);
}

void showLine(const std::string &line) {
  if (startsWith(line, "ERROR")) showError(line);
  else if (gScreen.forward) std::fputs(line.c_str(), stdout);
}

ssize_t screenWrite(void *, const char *buf, size_t size) {
  gScreen.pending.append(buf, size);
  std::string::size_type start = 0, end;
  while ((end = gScreen.pending.find('\n', start)) != std::string::npos) {
    showLine(gScreen.pending.substr(start, end + 1 - start));
    start = end + 1;
  }
  gScreen.pending.erase(0, start);
  return static_cast<ssize_t>(size);
}

int screenClose(void *) {
  if (!gScreen.pending.empty()) showLine(gScreen.pending + "\n");
  gScreen.pending.clear();
  std::fflush(stdout);
  return 0;
}

}  // namespace

namespace soilcfd {

FILE *openLiggghtsScreen(bool forward) {
  gScreen.forward = forward;
  cookie_io_functions_t io = {nullptr, screenWrite, nullptr, screenClose};
  FILE *f = fopencookie(nullptr, "w", io);
  if (f) setvbuf(f, nullptr, _IOLBF, 0);
  return f;
}

void forwardLiggghtsScreen(bool forward) {
  std::fflush(stdout);
  gScreen.forward = forward;
}

void setLiggghtsActivity(const std::string &activity) { gScreen.activity = activity; }

void setLiggghtsCommandSource(std::string (*command)()) { gScreen.command = command; }

}  // namespace soilcfd
