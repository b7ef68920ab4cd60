#include "io/config.h"

#include <cmath>
#include <fstream>
#include <sstream>

namespace braid {

namespace {

std::string line_of(const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  if (m.line < 0) return "";
  return " (line " + std::to_string(m.line + 1) + ")";
}

// Duplicate keys anywhere in the tree (yaml-cpp keeps both entries of a map).
// Also refuses non-scalar keys and nesting deeper than 64 levels (a YAML alias that
// contains itself, `a: &x [*x]`, is infinitely deep: it overflowed the stack here; found
// by fuzzing, fuzz/regressions/config-recursive-alias).
void check_duplicates(const YAML::Node& n, const std::string& file, const std::string& path, int depth = 0) {
  if (depth > 64)
    throw InputError(file + ": '" + path.substr(0, 200) + "...' is nested deeper than 64 levels (a recursive alias?)");
  if (n.IsMap()) {
    std::set<std::string> seen;
    for (const auto& kv : n) {
      if (!kv.first.IsScalar())
        throw InputError(file + ": a key below '" + path + "' is not a plain word" + line_of(kv.first));
      const std::string k = kv.first.as<std::string>();
      const std::string p = path.empty() ? k : path + "." + k;
      if (!seen.insert(k).second)
        throw InputError(file + ": duplicate key '" + p + "'" + line_of(kv.first));
      check_duplicates(kv.second, file, p, depth + 1);
    }
  } else if (n.IsSequence()) {
    for (size_t i = 0; i < n.size(); ++i)
      check_duplicates(n[i], file, path + "[" + std::to_string(i) + "]", depth + 1);
  }
}

template <class T> const char* type_name();
template <> const char* type_name<double>() { return "a number"; }
template <> const char* type_name<int>() { return "an integer"; }
template <> const char* type_name<bool>() { return "true or false"; }
template <> const char* type_name<std::string>() { return "a string"; }

}  // namespace

Config Config::parse(const std::string& text, const std::string& name) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(name + ": YAML syntax error at line " + std::to_string(e.mark.line + 1) +
                     ", column " + std::to_string(e.mark.column + 1) + ": " + e.msg);
  }
  if (!root.IsMap()) throw InputError(name + ": expected a map of keys at the top level");
  check_duplicates(root, name, "");
  return Config(root, name, "", std::make_shared<std::set<std::string>>());
}

Config Config::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open config file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse(ss.str(), path);
}

std::string Config::dir() const {
  const auto slash = file_.find_last_of('/');
  return slash == std::string::npos ? "." : file_.substr(0, slash);
}

std::string Config::key_path(const std::string& key) const {
  if (key.empty()) return path_;
  return path_.empty() ? key : path_ + "." + key;
}

std::string Config::where(const std::string& key) const {
  std::string s = file_ + ": key '" + key_path(key) + "'";
  YAML::Node n = key.empty() ? node_ : lookup(key);
  s += line_of(n ? n : node_);
  return s;
}

void Config::fail(const std::string& key, const std::string& message) const {
  throw InputError(where(key) + ": " + message);
}

YAML::Node Config::lookup(const std::string& key) const {
  if (!node_.IsMap()) return YAML::Node();
  for (const auto& kv : node_)
    if (kv.first.as<std::string>() == key) return kv.second;
  return YAML::Node();
}

bool Config::has(const std::string& key) const {
  YAML::Node n = lookup(key);
  return n && !n.IsNull();
}

void Config::mark(const std::string& key) const { used_->insert(key_path(key)); }

Config Config::child(const std::string& key) const {
  YAML::Node n = lookup(key);
  if (!n) fail(key, "missing (required)");
  mark(key);
  return Config(n, file_, key_path(key), used_);
}

std::vector<Config> Config::items(const std::string& key) const {
  YAML::Node n = lookup(key);
  if (!n) fail(key, "missing (required)");
  if (!n.IsSequence()) fail(key, "expected a list");
  mark(key);
  std::vector<Config> out;
  for (size_t i = 0; i < n.size(); ++i) {
    const std::string p = key_path(key) + "[" + std::to_string(i) + "]";
    used_->insert(p);
    out.push_back(Config(n[i], file_, p, used_));
  }
  return out;
}

std::vector<std::string> Config::keys() const {
  std::vector<std::string> out;
  if (node_.IsMap())
    for (const auto& kv : node_) out.push_back(kv.first.as<std::string>());
  return out;
}

template <class T> T Config::get(const std::string& key) const {
  YAML::Node n = lookup(key);
  if (!n || n.IsNull()) fail(key, std::string("missing (required, ") + type_name<T>() + ")");
  mark(key);
  if (!n.IsScalar()) fail(key, std::string("expected ") + type_name<T>());
  try {
    return n.as<T>();
  } catch (const YAML::Exception&) {
    fail(key, std::string("expected ") + type_name<T>() + ", got '" + n.Scalar() + "'");
  }
}

template <class T> T Config::as() const {
  if (!node_.IsScalar()) throw InputError(where() + ": expected " + type_name<T>());
  try {
    return node_.as<T>();
  } catch (const YAML::Exception&) {
    throw InputError(where() + ": expected " + type_name<T>() + ", got '" + node_.Scalar() + "'");
  }
}

template double Config::get<double>(const std::string&) const;
template int Config::get<int>(const std::string&) const;
template bool Config::get<bool>(const std::string&) const;
template std::string Config::get<std::string>(const std::string&) const;
template double Config::as<double>() const;
template int Config::as<int>() const;
template bool Config::as<bool>() const;
template std::string Config::as<std::string>() const;

double Config::positive(const std::string& key) const {
  const double v = get<double>(key);
  if (!(v > 0) || !std::isfinite(v)) fail(key, "must be > 0, got " + std::to_string(v));
  return v;
}
double Config::positive_or(const std::string& key, double fallback) const {
  return has(key) ? positive(key) : fallback;
}
double Config::non_negative(const std::string& key) const {
  const double v = get<double>(key);
  if (!(v >= 0) || !std::isfinite(v)) fail(key, "must be >= 0, got " + std::to_string(v));
  return v;
}
double Config::non_negative_or(const std::string& key, double fallback) const {
  return has(key) ? non_negative(key) : fallback;
}
double Config::in_range(const std::string& key, double lo, double hi) const {
  const double v = get<double>(key);
  if (!(v >= lo && v <= hi))
    fail(key, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                  std::to_string(v));
  return v;
}
double Config::in_range_or(const std::string& key, double lo, double hi, double fallback) const {
  return has(key) ? in_range(key, lo, hi) : fallback;
}

std::string Config::choice(const std::string& key, const std::vector<std::string>& allowed) const {
  const std::string v = get<std::string>(key);
  for (const auto& a : allowed)
    if (a == v) return v;
  std::string list;
  for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
  fail(key, "expected one of {" + list + "}, got '" + v + "'");
}
std::string Config::choice_or(const std::string& key, const std::vector<std::string>& allowed,
                              const std::string& fallback) const {
  return has(key) ? choice(key, allowed) : fallback;
}

std::vector<double> Config::numbers(const std::string& key, int n) const {
  YAML::Node node = lookup(key);
  if (!node) fail(key, "missing (required list of numbers)");
  mark(key);
  if (!node.IsSequence()) fail(key, "expected a list of numbers");
  if (n >= 0 && static_cast<int>(node.size()) != n)
    fail(key, "expected " + std::to_string(n) + " numbers, got " + std::to_string(node.size()));
  std::vector<double> out;
  for (size_t i = 0; i < node.size(); ++i) {
    try {
      out.push_back(node[i].as<double>());
    } catch (const YAML::Exception&) {
      fail(key, "entry " + std::to_string(i) + " is not a number");
    }
    if (!std::isfinite(out.back())) fail(key, "entry " + std::to_string(i) + " is not finite");
  }
  return out;
}

std::string Config::path(const std::string& key) const {
  const std::string p = get<std::string>(key);
  if (p.empty()) fail(key, "empty path");
  return p[0] == '/' ? p : dir() + "/" + p;
}

void Config::collect_unused(const YAML::Node& n, const std::string& path,
                            std::vector<std::string>& out) const {
  if (!n.IsMap()) return;
  for (const auto& kv : n) {
    const std::string k = kv.first.as<std::string>();
    const std::string p = path.empty() ? k : path + "." + k;
    if (!used_->count(p)) {
      out.push_back("'" + p + "'" + line_of(kv.first));
      continue;
    }
    if (kv.second.IsMap()) collect_unused(kv.second, p, out);
    if (kv.second.IsSequence())
      for (size_t i = 0; i < kv.second.size(); ++i) {
        const std::string pi = p + "[" + std::to_string(i) + "]";
        if (used_->count(pi)) collect_unused(kv.second[i], pi, out);
      }
  }
}

void Config::check_unused() const {
  std::vector<std::string> bad;
  collect_unused(node_, path_, bad);
  if (bad.empty()) return;
  std::string msg = file_ + ": unknown key";
  msg += bad.size() > 1 ? "s " : " ";
  for (size_t i = 0; i < bad.size(); ++i) msg += (i ? ", " : "") + bad[i];
  throw InputError(msg + " (check spelling and units suffix)");
}

}  // namespace braid
