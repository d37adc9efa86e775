// Writes the README's keyword tables anew from the declarations (settings.hpp):
//   settings_doc README.md          rewrite the blocks in place
//   settings_doc --check README.md  exit 1 if they differ (what tests/adapter/SettingsTest does)
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "soilcfd/errors.hpp"
#include "soilcfd/settings.hpp"

int main(int argc, char** argv) {
  const bool check = argc == 3 && std::string(argv[1]) == "--check";
  if (argc != 2 && !check) {
    std::cerr << "usage: settings_doc [--check] README.md\n";
    return 2;
  }
  const std::string path = argv[argc - 1];
  std::ifstream in(path);
  if (!in) {
    std::cerr << "settings_doc: cannot read " << path << "\n";
    return 2;
  }
  std::stringstream text;
  text << in.rdbuf();
  try {
    const std::string updated = soilcfd::updateSettingsBlocks(text.str());
    if (updated == text.str()) return 0;
    if (check) {
      std::cerr << path << ": keyword tables differ from the declarations; run build/adapter/settings_doc " << path
                << "\n";
      return 1;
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
  return 0;
}
