// Restart points: the checksum against published FNV-1a values, durable writes leave no
// temporary file, the manifest reads back what was written and refuses damage, and a
// restart point with a truncated, replaced or unlisted file is named as such.
#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include "soilcfd/durable_file.hpp"
#include "soilcfd/errors.hpp"
#include "soilcfd/restart_manifest.hpp"

namespace soilcfd {
namespace {

std::uint64_t fnv(const std::string& s) { return digestText(s).checksum; }

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

bool exists(const std::string& path) {
  struct stat st;
  return ::stat(path.c_str(), &st) == 0;
}

class RestartFolder : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/soilcfd-restart-test-XXXXXX";
    ASSERT_NE(::mkdtemp(tmpl), nullptr);
    dir_ = tmpl;
  }
  void TearDown() override { std::system(("rm -rf '" + dir_ + "'").c_str()); }

  // A complete restart point of time `t` with these file contents.
  RestartManifest writePoint(const std::string& t, const std::string& restart, const std::string& coupling) {
    const RestartPointFiles f = restartPointFiles(dir_, t);
    writeDurably(f.restart, restart, "demRestart/" + t + ".restart");
    writeDurably(f.coupling, coupling, "demRestart/" + t + ".coupling");
    RestartManifest m;
    m.cfdTime = t;
    m.demTime = 0.05;
    m.demStep = 10000;
    m.grains = 144;
    m.restart = {t + ".restart", digestText(restart)};
    m.coupling = {t + ".coupling", digestText(coupling)};
    writeDurably(f.manifest, manifestText(m), "demRestart/" + t + ".manifest");
    return m;
  }

  std::string dir_;
};

TEST(Checksum, MatchesPublishedFnv1a64Values) {
  EXPECT_EQ(fnv(""), 0xcbf29ce484222325ULL);
  EXPECT_EQ(fnv("a"), 0xaf63dc4c8601ec8cULL);
  EXPECT_EQ(fnv("foobar"), 0x85944171f73967e8ULL);
  Fnv1a64 pieces;
  pieces.update("foo", 3);
  pieces.update("bar", 3);
  EXPECT_EQ(pieces.value(), fnv("foobar"));
  std::uint64_t back = 0;
  EXPECT_TRUE(fromHex(toHex(0x85944171f73967e8ULL), back));
  EXPECT_EQ(back, 0x85944171f73967e8ULL);
  EXPECT_FALSE(fromHex("85944171f73967e", back));
  EXPECT_FALSE(fromHex("85944171f73967eZ", back));
}

TEST_F(RestartFolder, DurableWriteLeavesTheFileAndNoTemporary) {
  const std::string path = dir_ + "/a.coupling";
  writeDurably(path, "nextSteps 100;\n", "demRestart/a.coupling");
  EXPECT_EQ(readAll(path), "nextSteps 100;\n");
  EXPECT_FALSE(exists(temporaryName(path)));
  const FileDigest d = digestFile(path, "a");
  EXPECT_EQ(d.bytes, 15);
  EXPECT_EQ(d.checksum, fnv("nextSteps 100;\n"));
}

TEST_F(RestartFolder, FailedWritesNameTheFileAndTheReason) {
  try {
    writeDurably(dir_ + "/missing/a.coupling", "x", "demRestart/a.coupling");
    FAIL() << "no error";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("demRestart/a.coupling: cannot be written (No such file or directory)"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(commitDurably(dir_ + "/none.tmp", dir_ + "/none", "none"), FileError);
  EXPECT_THROW(digestFile(dir_ + "/none", "none"), FileError);
  EXPECT_NO_THROW(checkWritableFolder(dir_ + "/sub", "demRestart"));
  EXPECT_FALSE(exists(dir_ + "/sub/.write-probe"));
  EXPECT_FALSE(fileSystemFull(dir_));
}

TEST_F(RestartFolder, SyncsATimeDirectoryOrNamesWhatFailed) {
  ::mkdir((dir_ + "/0.05").c_str(), 0755);
  ::mkdir((dir_ + "/0.05/uniform").c_str(), 0755);
  std::ofstream(dir_ + "/0.05/U") << "field";
  std::ofstream(dir_ + "/0.05/uniform/time") << "value 0.05;";
  EXPECT_NO_THROW(syncTree(dir_ + "/0.05", "0.05/"));
  try {
    syncTree(dir_ + "/0.1", "0.1/");
    FAIL() << "no error";
  } catch (const FileError& e) {
    EXPECT_EQ(std::string(e.what()), "0.1/: cannot open it to sync it (No such file or directory)");
  }
}

TEST_F(RestartFolder, CommitRenamesAnotherProgramsFile) {
  const std::string tmp = temporaryName(dir_ + "/0.1.restart");
  std::ofstream(tmp) << "state";
  commitDurably(tmp, dir_ + "/0.1.restart", "demRestart/0.1.restart");
  EXPECT_FALSE(exists(tmp));
  EXPECT_EQ(readAll(dir_ + "/0.1.restart"), "state");
}

TEST(Manifest, ReadsBackWhatWasWritten) {
  RestartManifest m;
  m.cfdTime = "0.05";
  m.demTime = 0.05000000000000001;
  m.demStep = 10000;
  m.grains = 5184;
  m.restart = {"0.05.restart", {1234567, 0x0123456789abcdefULL}};
  m.coupling = {"0.05.coupling", {120, 0xfedcba9876543210ULL}};
  const RestartManifest r = parseManifest(manifestText(m), "demRestart/0.05.manifest");
  EXPECT_EQ(r.cfdTime, "0.05");
  EXPECT_EQ(r.demTime, m.demTime);  // all 17 digits
  EXPECT_EQ(r.demStep, 10000);
  EXPECT_EQ(r.grains, 5184);
  EXPECT_EQ(r.restart.name, "0.05.restart");
  EXPECT_EQ(r.restart.digest.bytes, 1234567);
  EXPECT_EQ(r.restart.digest.checksum, 0x0123456789abcdefULL);
  EXPECT_EQ(r.coupling.digest.checksum, 0xfedcba9876543210ULL);
}

TEST(Manifest, RefusesDamageNamingTheFile) {
  RestartManifest m;
  m.cfdTime = "0.05";
  m.restart = {"0.05.restart", {10, 1}};
  m.coupling = {"0.05.coupling", {10, 2}};
  const std::string good = manifestText(m);
  const std::string shown = "demRestart/0.05.manifest";
  auto message = [&](const std::string& text) {
    try {
      parseManifest(text, shown);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  // cut before its last line: the coupling file is no longer listed
  const std::string cut = good.substr(0, good.rfind("coupling ="));
  EXPECT_NE(message(cut).find(shown + ": no 'coupling' entry"), std::string::npos) << message(cut);
  EXPECT_NE(message(good + "grains = 3\n").find("'grains' twice"), std::string::npos);
  std::string negative = good;
  negative.replace(negative.find("grains = 0"), 10, "grains = -1");
  EXPECT_NE(message(negative).find("grains = '-1' is not a whole number"), std::string::npos);
  std::string badSum = good;
  badSum.replace(badSum.find("fnv1a64:"), 9, "crc32:");
  EXPECT_NE(message(badSum).find("restart = "), std::string::npos) << message(badSum);
  std::string otherFormat = good;
  otherFormat.replace(otherFormat.find("soilcfd-restart 1"), 17, "soilcfd-restart 9");
  EXPECT_NE(message(otherFormat).find("this soilFoam reads 'soilcfd-restart 1'"), std::string::npos);
  EXPECT_EQ(message(""), shown + ": no 'format' entry (the manifest is damaged: it is written whole or not at "
                                 "all, so something else changed it)");
}

TEST_F(RestartFolder, CompletePointIsAccepted) {
  writePoint("0.05", std::string(1000, 'r'), "nextSteps 100;\n");
  RestartManifest m;
  EXPECT_EQ(restartPointProblem(dir_, "demRestart", "0.05", &m), "");
  EXPECT_EQ(m.grains, 144);
}

TEST_F(RestartFolder, TruncatedRestartIsNamedWithBothSizes) {
  writePoint("0.05", std::string(1000, 'r'), "nextSteps 100;\n");
  ASSERT_EQ(::truncate((dir_ + "/0.05.restart").c_str(), 900), 0);
  EXPECT_EQ(restartPointProblem(dir_, "demRestart", "0.05"),
            "demRestart/0.05.restart: 900 bytes, the manifest says 1000 (truncated or damaged)");
}

TEST_F(RestartFolder, ReplacedOrEmptyFilesAreNamed) {
  writePoint("0.05", std::string(1000, 'r'), "nextSteps 100;\n");
  std::ofstream(dir_ + "/0.05.restart") << std::string(1000, 'x');
  EXPECT_NE(restartPointProblem(dir_, "demRestart", "0.05").find("demRestart/0.05.restart: checksum"),
            std::string::npos);
  writePoint("0.05", std::string(1000, 'r'), "nextSteps 100;\n");
  std::ofstream(dir_ + "/0.05.coupling", std::ios::trunc).flush();
  EXPECT_EQ(restartPointProblem(dir_, "demRestart", "0.05"),
            "demRestart/0.05.coupling: 0 bytes, the manifest says 15 (truncated or damaged)");
  ::unlink((dir_ + "/0.05.coupling").c_str());
  EXPECT_NE(restartPointProblem(dir_, "demRestart", "0.05")
                .find("demRestart/0.05.coupling: cannot be read (No such file or directory)"),
            std::string::npos);
}

TEST_F(RestartFolder, MissingManifestOrStateIsNamed) {
  writePoint("0.05", "r", "c");
  ::unlink((dir_ + "/0.05.manifest").c_str());
  EXPECT_NE(restartPointProblem(dir_, "demRestart", "0.05")
                .find("demRestart/0.05.restart has no manifest (demRestart/0.05.manifest)"),
            std::string::npos);
  EXPECT_EQ(restartPointProblem(dir_, "demRestart", "0.2"),
            "there is no DEM state for t = 0.2 (no demRestart/0.2.manifest)");
}

TEST_F(RestartFolder, ManifestOfAnotherTimeIsRefused) {
  writePoint("0.05", "r", "c");
  std::system(("cp '" + dir_ + "/0.05.manifest' '" + dir_ + "/0.1.manifest'").c_str());
  EXPECT_NE(restartPointProblem(dir_, "demRestart", "0.1").find("cfd_time = 0.05, but it stands for t = 0.1"),
            std::string::npos);
}

TEST_F(RestartFolder, TimesAreListedLatestFirst) {
  writePoint("0.05", "r", "c");
  writePoint("0.1", "r", "c");
  writePoint("0.015", "r", "c");
  std::ofstream(dir_ + "/0.2.restart") << "no manifest";
  const std::vector<std::string> times = restartPointTimes(dir_);
  ASSERT_EQ(times.size(), 3u);
  EXPECT_EQ(times[0], "0.1");
  EXPECT_EQ(times[1], "0.05");
  EXPECT_EQ(times[2], "0.015");
}

}  // namespace
}  // namespace soilcfd
