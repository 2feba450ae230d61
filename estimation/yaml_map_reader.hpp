#pragma once
// Reads the members of one YAML map for a configuration loader, remembering which keys were
// consumed so that leftovers are reported as unknown (a typo never silently leaves a default in
// place). Every error is thrown as `Error` (any exception constructible from a string) with the
// message "FILE:LINE: key.path: what was expected". Used by the resiliency configuration and the
// simulator's world files alike, so both report bad input the same way.
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <set>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace hero {

template <typename Error>
class YamlMapReader {
 public:
  YamlMapReader(const YAML::Node& node, const std::string& file, std::string path)
      : node_(node), file_(file), path_(std::move(path)) {
    if (!node_.IsMap()) fail(node_, "expected a map");
  }

  [[noreturn]] void fail(const YAML::Node& at, const std::string& what) const {
    throw Error(file_ + ":" + std::to_string(at.Mark().line + 1) + ": " +
                (path_.empty() ? std::string("(root)") : path_) + ": " + what);
  }
  [[noreturn]] void failKey(const YAML::Node& at, const std::string& key,
                            const std::string& what) const {
    throw Error(file_ + ":" + std::to_string(at.Mark().line + 1) + ": " + keyPath(key) + ": " +
                what);
  }
  std::string keyPath(const std::string& key) const {
    return path_.empty() ? key : path_ + "." + key;
  }
  const std::string& file() const { return file_; }
  const YAML::Node& node() const { return node_; }

  YAML::Node get(const std::string& key) {
    seen_.insert(key);
    return node_[key];
  }
  YAML::Node require(const std::string& key) {
    YAML::Node n = get(key);
    if (!n) fail(node_, "missing required key '" + key + "'");
    return n;
  }

  double toNumber(const YAML::Node& n, const std::string& key, double min, double max) const {
    if (!n.IsScalar()) failKey(n, key, "expected a number");
    double v = 0.0;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      failKey(n, key, "expected a number, got '" + n.Scalar() + "'");
    }
    if (!std::isfinite(v) || v < min || v > max) {
      failKey(n, key, "value " + n.Scalar() + " out of range [" + fmt(min) + ", " + fmt(max) + "]");
    }
    return v;
  }
  // Optional keys: `out` keeps its value (the default) when the key is absent.
  void number(const std::string& key, double& out, double min, double max) {
    const YAML::Node n = get(key);
    if (n) out = toNumber(n, key, min, max);
  }
  void count(const std::string& key, std::uint32_t& out, std::uint32_t max) {
    double v = out;
    number(key, v, 0.0, max);
    if (v != std::floor(v)) failKey(get(key), key, "expected a whole number");
    out = static_cast<std::uint32_t>(v);
  }
  void integer(const std::string& key, int& out, int min, int max) {
    double v = out;
    number(key, v, min, max);
    if (v != std::floor(v)) failKey(get(key), key, "expected a whole number");
    out = static_cast<int>(v);
  }
  void boolean(const std::string& key, bool& out) {
    const YAML::Node n = get(key);
    if (!n) return;
    try {
      out = n.as<bool>();
    } catch (const YAML::Exception&) {
      failKey(n, key, "expected true or false, got " + describe(n));
    }
  }
  std::string text(const std::string& key, bool required) {
    const YAML::Node n = required ? require(key) : get(key);
    if (!n) return {};
    if (!n.IsScalar() || n.Scalar().empty()) failKey(n, key, "expected a non-empty string");
    return n.Scalar();
  }
  Eigen::Vector3d vector3(const YAML::Node& n, const std::string& key) const {
    if (!n.IsSequence() || n.size() != 3) failKey(n, key, "expected [x, y, z] in metres");
    Eigen::Vector3d v;
    for (std::size_t i = 0; i < 3; ++i) v[static_cast<int>(i)] = toNumber(n[i], key, -1e5, 1e5);
    return v;
  }
  Eigen::Vector3d vector3(const std::string& key) { return vector3(require(key), key); }

  // Reads an optional sub-map with fn(YamlMapReader&).
  template <typename Fn>
  void section(const std::string& key, Fn fn) {
    const YAML::Node n = get(key);
    if (!n) return;
    YamlMapReader sub(n, file_, keyPath(key));
    fn(sub);
    sub.finish();
  }
  // Calls fn(YamlMapReader&, index) for each map of an optional list.
  template <typename Fn>
  void list(const std::string& key, Fn fn) {
    const YAML::Node n = get(key);
    if (!n) return;
    if (!n.IsSequence()) failKey(n, key, "expected a list");
    for (std::size_t i = 0; i < n.size(); ++i) {
      YamlMapReader item(n[i], file_, keyPath(key) + "[" + std::to_string(i) + "]");
      fn(item, i);
      item.finish();
    }
  }

  // Fails on the first key neither read nor in `allowed` (keys another loader owns).
  void finish(const std::vector<std::string>& allowed = {}) const {
    for (const auto& kv : node_) {
      const std::string key = kv.first.Scalar();
      if (seen_.count(key) == 0 &&
          std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
        fail(kv.first, "unknown key '" + key + "'");
      }
    }
  }

 private:
  // What a node holds, for an error message: its text, or its shape when it has no text.
  static std::string describe(const YAML::Node& n) {
    if (n.IsSequence()) return "a list";
    if (n.IsMap()) return "a map";
    if (n.IsNull()) return "nothing (an empty value)";
    return "'" + n.Scalar() + "'";
  }
  static std::string fmt(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
  }

  YAML::Node node_;
  const std::string& file_;
  std::string path_;
  std::set<std::string> seen_;
};

}  // namespace hero
