// Strict reading of YAML configuration files.
//
// yaml-cpp accepts duplicate and unknown keys silently (ECOSYSTEM.md).  Config rejects
// duplicates when the file is loaded and, through check_unused(), every key that no
// reader consumed; every error names the file, the key path and the line, and is an
// InputError (exit code 2).
//
// Units are part of the key names (`outer_diameter_mm`, `youngs_modulus_GPa`,
// `duration_s`); readers convert to SI at the point of reading.
//
//   Config cfg = Config::load("stent.yaml");
//   double d = 1e-3 * cfg.positive("outer_diameter_mm");
//   int n = cfg.get_or<int>("wires", 24);
//   Config mat = cfg.child("material");
//   cfg.check_unused();      // unknown keys anywhere below cfg -> InputError
#pragma once

#include <memory>
#include <set>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "core/errors.h"

namespace braid {

class Config {
 public:
  /// Parse a file; syntax errors and duplicate keys are InputErrors with line numbers.
  static Config load(const std::string& path);
  /// Parse a string (tests); `name` stands in for the file name in messages.
  static Config parse(const std::string& text, const std::string& name = "<string>");

  bool has(const std::string& key) const;
  /// A required map (or any node) below this one.
  Config child(const std::string& key) const;
  /// Elements of a required sequence.
  std::vector<Config> items(const std::string& key) const;
  /// Keys of this map, in file order.
  std::vector<std::string> keys() const;
  bool is_map() const { return node_.IsMap(); }
  bool is_sequence() const { return node_.IsSequence(); }

  template <class T> T get(const std::string& key) const;
  template <class T> T get_or(const std::string& key, const T& fallback) const {
    return has(key) ? get<T>(key) : fallback;
  }
  /// The value of this node itself (for sequence items).
  template <class T> T as() const;

  /// Numbers with a range check: (0, inf), [0, inf), [lo, hi].
  double positive(const std::string& key) const;
  double positive_or(const std::string& key, double fallback) const;
  double non_negative(const std::string& key) const;
  double non_negative_or(const std::string& key, double fallback) const;
  double in_range(const std::string& key, double lo, double hi) const;
  double in_range_or(const std::string& key, double lo, double hi, double fallback) const;
  /// One of the allowed words.
  std::string choice(const std::string& key, const std::vector<std::string>& allowed) const;
  std::string choice_or(const std::string& key, const std::vector<std::string>& allowed,
                        const std::string& fallback) const;
  /// A sequence of exactly n numbers (n < 0: any length).
  std::vector<double> numbers(const std::string& key, int n = -1) const;
  /// A path relative to the directory of the config file, made absolute-ish.
  std::string path(const std::string& key) const;

  /// Throw an InputError for every key below this node that no reader touched.
  void check_unused() const;

  /// "file.yaml: key 'a.b.c' (line 12)".
  std::string where(const std::string& key = "") const;
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  const std::string& file() const { return file_; }
  std::string dir() const;

 private:
  Config(YAML::Node node, std::string file, std::string path,
         std::shared_ptr<std::set<std::string>> used)
      : node_(std::move(node)), file_(std::move(file)), path_(std::move(path)),
        used_(std::move(used)) {}
  YAML::Node lookup(const std::string& key) const;
  std::string key_path(const std::string& key) const;
  void mark(const std::string& key) const;
  void collect_unused(const YAML::Node& n, const std::string& path,
                      std::vector<std::string>& out) const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::shared_ptr<std::set<std::string>> used_;
};

}  // namespace braid
