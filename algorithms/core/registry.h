// A registry of named methods of one family. Filled explicitly (each family's registry.cc),
// never by static self-registration, so the order and the contents are plain to read.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace castbench {

// Thrown for a name that is not registered; the message lists the known names.
class UnknownNameError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

bool IsValidMethodName(const std::string& name);  // [a-z0-9_]+

template <typename Interface>
class Registry {
 public:
  struct Entry {
    std::string name;
    std::string description;
    std::unique_ptr<const Interface> method;
  };

  explicit Registry(std::string family) : family_(std::move(family)) {}

  // Registers a method; throws std::logic_error on a bad or duplicate name.
  void Add(const std::string& name, const std::string& description,
           std::unique_ptr<const Interface> method) {
    if (!IsValidMethodName(name)) {
      throw std::logic_error(family_ + ": method name '" + name + "' is not [a-z0-9_]+");
    }
    if (index_.count(name) != 0) {
      throw std::logic_error(family_ + ": method '" + name + "' registered twice");
    }
    index_[name] = entries_.size();
    entries_.push_back(Entry{name, description, std::move(method)});
  }

  bool Contains(const std::string& name) const { return index_.count(name) != 0; }

  // The method called `name`; throws UnknownNameError naming the known ones.
  const Interface& Get(const std::string& name) const {
    auto it = index_.find(name);
    if (it == index_.end()) {
      std::string known;
      for (const auto& e : entries_) known += (known.empty() ? "" : ", ") + e.name;
      throw UnknownNameError("unknown " + family_ + " method '" + name + "' (known: " + known +
                             ")");
    }
    return *entries_[it->second].method;
  }

  const std::string& Description(const std::string& name) const {
    Get(name);
    return entries_[index_.at(name)].description;
  }

  std::vector<std::string> Names() const {
    std::vector<std::string> names;
    for (const auto& e : entries_) names.push_back(e.name);
    return names;
  }

  const std::string& family() const { return family_; }
  const std::vector<Entry>& entries() const { return entries_; }

 private:
  std::string family_;
  std::vector<Entry> entries_;
  std::map<std::string, std::size_t> index_;
};

}  // namespace castbench
