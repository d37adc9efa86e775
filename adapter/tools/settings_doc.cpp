// Writes the manual's keyword tables anew from the declarations (settings.hpp):
//   settings_doc README.md docs          rewrite the blocks in place (a folder: its *.md files)
//   settings_doc --check README.md docs  exit 1 if they differ (what tests/adapter/SettingsTest does)
//   settings_doc --values TABLE KEYWORD  the values a choice allows, one a line (the case
//                                        scripts check their options with it, so that the
//                                        names live in the registries only)
// Each declared table must have exactly one block among the files given (--check fails
// otherwise; a rewrite only warns, so that one page can be rewritten alone).
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "soilcfd/errors.hpp"
#include "soilcfd/settings.hpp"

namespace fs = std::filesystem;

namespace {

// The files named, folders replaced by the Markdown files under them (sorted).
std::vector<std::string> markdownFiles(const std::vector<std::string>& args) {
  std::vector<std::string> files;
  for (const std::string& a : args) {
    std::error_code ec;
    if (fs::is_directory(a, ec)) {
      std::vector<std::string> inDir;
      for (const auto& e : fs::recursive_directory_iterator(a))
        if (e.is_regular_file() && e.path().extension() == ".md") inDir.push_back(e.path().string());
      std::sort(inDir.begin(), inDir.end());
      files.insert(files.end(), inDir.begin(), inDir.end());
    } else {
      files.push_back(a);
    }
  }
  return files;
}

int countOf(const std::string& text, const std::string& what) {
  int n = 0;
  for (std::size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + what.size())) ++n;
  return n;
}

}  // namespace

// The allowed values of TABLE's choice KEYWORD, one a line; 2 with a message if none.
int printValues(const std::string& table, const std::string& keyword) {
  const auto found = soilcfd::settingTables().find(table);
  if (found == soilcfd::settingTables().end()) {
    std::cerr << "settings_doc: no table '" << table << "'\n";
    return 2;
  }
  const soilcfd::Setting* setting = found->second->find(keyword);
  if (!setting || setting->kind != soilcfd::SettingKind::Choice || !setting->values) {
    std::cerr << "settings_doc: " << table << " has no choice '" << keyword << "'\n";
    return 2;
  }
  for (const auto& value : setting->values()) std::cout << value.first << "\n";
  return 0;
}

int main(int argc, char** argv) {
  if (argc == 4 && std::string(argv[1]) == "--values") return printValues(argv[2], argv[3]);
  const bool check = argc >= 2 && std::string(argv[1]) == "--check";
  std::vector<std::string> args(argv + 1 + (check ? 1 : 0), argv + argc);
  if (args.empty()) {
    std::cerr << "usage: settings_doc [--check] FILE.md|FOLDER ...   (e.g. settings_doc README.md docs)\n"
                 "       settings_doc --values TABLE KEYWORD   (e.g. settings_doc --values constant/couplingProperties voidFraction)\n";
    return 2;
  }
  const std::vector<std::string> files = markdownFiles(args);
  std::map<std::string, int> blocks;  // table name -> blocks found
  int status = 0;
  for (const std::string& path : files) {
    std::ifstream in(path);
    if (!in) {
      std::cerr << "settings_doc: cannot read " << path << "\n";
      return 2;
    }
    std::stringstream text;
    text << in.rdbuf();
    for (const auto& entry : soilcfd::settingTables())
      blocks[entry.first] += countOf(text.str(), "<!-- settings: " + entry.first + " -->");
    try {
      const std::string updated = soilcfd::updateSettingsBlocks(text.str());
      if (updated == text.str()) continue;
      if (check) {
        std::cerr << path << ": keyword tables differ from the declarations; run build/adapter/settings_doc "
                     "README.md docs\n";
        status = 1;
        continue;
      }
      const std::string tmp = path + ".tmp";
      std::ofstream(tmp) << updated;
      if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        std::cerr << "settings_doc: cannot replace " << path << "\n";
        return 2;
      }
      std::cout << "settings_doc: " << path << " updated\n";
    } catch (const soilcfd::ConfigError& e) {
      std::cerr << path << ": " << e.what() << "\n";
      return 2;
    }
  }
  for (const auto& [name, n] : blocks) {
    if (n == 1) continue;
    std::cerr << "settings_doc: " << (check ? "" : "warning: ") << "table '" << name << "' has " << n
              << " blocks in the files given; the manual needs exactly one ('<!-- settings: " << name
              << " -->' ... '<!-- end settings -->')\n";
    if (check && status == 0) status = 1;
  }
  return status;
}
