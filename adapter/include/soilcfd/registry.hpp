#pragma once
// Name -> factory registry. A new model is one file that registers itself with one
// line (a static Registrar); nothing else is edited. An unknown name produces an error
// that lists every registered name with its one-line description.
#include <functional>
#include <map>
#include <memory>
#include <string>

#include "soilcfd/errors.hpp"

namespace soilcfd {

template <class Base>
class Registry {
 public:
  using Factory = std::function<std::unique_ptr<Base>()>;
  struct Entry {
    Factory make;
    std::string description;
  };

  static Registry& instance() {
    static Registry registry;
    return registry;
  }

  void add(const std::string& name, std::string description, Factory make) {
    entries_[name] = Entry{std::move(make), std::move(description)};
  }

  bool has(const std::string& name) const { return entries_.count(name) != 0; }

  // `where` names the file or command and the keyword, e.g. "couplingProperties: voidFraction".
  std::unique_ptr<Base> create(const std::string& name, const std::string& where) const {
    auto it = entries_.find(name);
    if (it == entries_.end()) {
      throw ConfigError(where + ": unknown value '" + name + "'; allowed: " + allowed());
    }
    return it->second.make();
  }

  std::string allowed() const {
    std::string list;
    for (const auto& [name, entry] : entries_) {
      if (!list.empty()) list += ", ";
      list += name + " (" + entry.description + ")";
    }
    return list;
  }

  const std::map<std::string, Entry>& entries() const { return entries_; }

 private:
  std::map<std::string, Entry> entries_;
};

// Registers `Derived` under `name` at static-initialisation time.
template <class Base, class Derived>
struct Registrar {
  Registrar(const std::string& name, std::string description) {
    Registry<Base>::instance().add(name, std::move(description),
                                   [] { return std::make_unique<Derived>(); });
  }
};

}  // namespace soilcfd
